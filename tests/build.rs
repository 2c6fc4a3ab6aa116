//! The layout zoo (tests/layout) through effectc-build, as a user's build script would compile
//! it: the suite includes the generated module and checks every struct it holds.

fn main() -> Result<(), effectc_build::Error> {
    effectc_build::compile("layout")?;
    Ok(())
}
