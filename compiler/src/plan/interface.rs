//! The stages' interface: the varyings the vertex stage writes for the fragment stage (by
//! name, or by location where a stage links so), and the attributes the effect file names.
//!
//! Consumes the stages' [`StageInfo`] and the effect; produces diagnostics.

use super::*;

pub(super) fn interface(v: &StageInfo, f: &StageInfo, diags: &mut Vec<Diagnostic>) {
    // GLSL links varyings by name; WGSL and SPIR-V by location, as WebGPU does, so a pair
    // with one of them is checked by location (a GLSL stage's varyings are where `link` put
    // them).
    let by_location = v.links_by_location || f.links_by_location;
    for input in &f.inputs {
        let out = v.outputs.iter().find(|o| {
            if by_location {
                o.location == input.location
            } else {
                o.name == input.name
            }
        });
        // Two GLSL stages link by name, and an input with a location of its own (GLSL 4.10,
        // ESSL 3.10) links with the output at that location whatever its name.
        let out = out.or_else(|| {
            let at = input.location.filter(|_| !by_location)?;
            v.outputs.iter().find(|o| o.location == Some(at))
        });
        match out {
            None => diags.push(
                Diagnostic::error(
                    Code::VaryingNotWritten,
                    match (by_location, input.location) {
                        (true, Some(l)) => format!(
                            "the fragment input `{}` (location {l}) is not written by the vertex stage",
                            input.name
                        ),
                        _ => format!(
                            "the fragment input `{}` is not written by the vertex stage",
                            input.name
                        ),
                    },
                )
                .with_primary(input.span.clone(), "read here")
                .with_note(if by_location {
                    "varyings are matched by location"
                } else {
                    "varyings are matched by name"
                }),
            ),
            Some(out) => {
                if out.ty != input.ty || out.array != input.array {
                    diags.push(
                        Diagnostic::error(
                            Code::VaryingType,
                            format!(
                                "the varying `{}` is `{}` in the vertex stage but `{}` in the fragment stage",
                                input.name,
                                type_text(&out.ty, out.array),
                                type_text(&input.ty, input.array)
                            ),
                        )
                        .with_primary(input.span.clone(), "fragment input")
                        .with_secondary(out.span.clone(), "vertex output"),
                    );
                }
                let norm = |i: &Option<String>| i.clone().unwrap_or_else(|| "smooth".into());
                if norm(&out.interpolation) != norm(&input.interpolation) {
                    diags.push(
                        Diagnostic::error(
                            Code::VaryingInterpolation,
                            format!(
                                "the varying `{}` is interpolated `{}` by the vertex stage but `{}` by the fragment stage",
                                input.name,
                                norm(&out.interpolation),
                                norm(&input.interpolation)
                            ),
                        )
                        .with_primary(input.span.clone(), "fragment input")
                        .with_secondary(out.span.clone(), "vertex output"),
                    );
                }
            }
        }
    }
}

pub(super) fn attributes(
    e: &Effect,
    loc: &Locator,
    vertex: Option<&StageInfo>,
    diags: &mut Vec<Diagnostic>,
) {
    let Some(v) = vertex else { return };
    for input in &v.inputs {
        if !e.attributes.contains_key(&input.name) && !v.implicit.contains_key(&input.name) {
            diags.push(
                Diagnostic::error(
                    Code::AttributeWithoutSemantic,
                    format!("the vertex input `{}` has no semantic in the effect file", input.name),
                )
                .with_primary(input.span.clone(), "declared here")
                .with_note(format!(
                    "add `\"{}\": Position,` (or Normal, TexCoord, TexCoord1, Tangent, Color) to `attributes`",
                    input.name
                )),
            );
        }
    }
    for name in e.attributes.keys() {
        if !v.inputs.iter().any(|i| &i.name == name) {
            diags.push(
                Diagnostic::warning(
                    Code::AttributeNotInput,
                    format!("the attribute `{name}` is not an input of the vertex stage"),
                )
                .with_primary(loc.key(&format!("attributes/{name}")), "declared here"),
            );
        }
    }
}
