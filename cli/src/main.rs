//! The `effectc` binary: the only place that touches the process's streams and exit code.

use std::io::IsTerminal;
use std::process::ExitCode;

fn main() -> ExitCode {
    // A panic inside a dependency is reported by the compiler as an internal error naming the
    // file; the default hook would print a second, less useful message.
    std::panic::set_hook(Box::new(|_| {}));
    // Mesa's Vulkan and EGL drivers look for a Wayland display and print an error when
    // XDG_RUNTIME_DIR is unset, as it is in CI containers; any existing folder quiets them.
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        // SAFETY: no other thread has been started yet.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir()) };
    }
    let is_terminal = std::io::stderr().is_terminal();
    let code = effectc::run(
        std::env::args_os(),
        &mut std::io::stdout().lock(),
        &mut std::io::stderr().lock(),
        is_terminal,
    );
    ExitCode::from(code)
}
