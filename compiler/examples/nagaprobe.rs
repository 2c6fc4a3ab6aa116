fn main() {
    let path = std::env::args().nth(1).unwrap();
    let stage = if path.ends_with(".vert") {
        naga::ShaderStage::Vertex
    } else {
        naga::ShaderStage::Fragment
    };
    let src = std::fs::read_to_string(&path).unwrap();
    let mut fe = naga::front::glsl::Frontend::default();
    let m = match fe.parse(&naga::front::glsl::Options::from(stage), &src) {
        Ok(m) => m,
        Err(e) => {
            println!("PARSE ERR {}", e.emit_to_string(&src));
            return;
        }
    };
    let info = match naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&m)
    {
        Ok(i) => i,
        Err(e) => {
            println!("VALID ERR {}", e.emit_to_string(&src));
            return;
        }
    };
    match naga::back::wgsl::write_string(&m, &info, naga::back::wgsl::WriterFlags::empty()) {
        Ok(s) => {
            println!("{s}");
            let m2 = naga::front::wgsl::parse_str(&s);
            match m2 {
                Err(e) => println!("REPARSE ERR {}", e.emit_to_string(&s)),
                Ok(m2) => match naga::valid::Validator::new(
                    naga::valid::ValidationFlags::all(),
                    naga::valid::Capabilities::default(),
                )
                .validate(&m2)
                {
                    Ok(_) => println!("REVALID OK"),
                    Err(e) => println!("REVALID ERR {}", e.emit_to_string(&s)),
                },
            }
        }
        Err(e) => println!("WGSL ERR {e}"),
    }
}
#[allow(dead_code)]
fn reparse(s: &str) {}
