//! Compiles every effect of the library into `OUT_DIR/effectc/` and generates `effects.rs`:
//! the whole build integration is this one call.

fn main() -> Result<(), effectc_build::Error> {
    effectc_build::compile("../../effects")?;
    Ok(())
}
