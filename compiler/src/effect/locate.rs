//! Finds where an entry of an effect file is written, so diagnostics about a texture, uniform or
//! render-state field can point at it. serde forgets positions, so this re-reads the (already
//! validated) RON text with a small tokenizer and records the span of every key by its path,
//! e.g. `textures/skybox`, `textures/skybox/sampler/min`, `render/depth_test`, `view`.

use std::collections::HashMap;
use std::ops::Range;

use crate::diag::{FileId, Span};

/// Key path → span of the key (or of the value for top-level scalars like `view`).
#[derive(Clone, Debug, Default)]
pub struct Locator {
    file: FileId,
    keys: HashMap<String, Range<usize>>,
    values: HashMap<String, Range<usize>>,
    duplicates: Vec<(String, Range<usize>)>,
}

impl Locator {
    pub fn new(text: &str, file: FileId) -> Self {
        let tokens = tokenize(text);
        let mut locator = Locator {
            file,
            ..Locator::default()
        };
        let mut pos = 0;
        // Skip an optional struct name (`Effect`) before the top-level parenthesis.
        if matches!(tokens.first(), Some(t) if t.kind == Kind::Ident) {
            pos = 1;
        }
        locator.walk(&tokens, &mut pos, "", 0);
        locator
    }

    /// The span of the key at `path` ("textures/skybox/sampler/min").
    pub fn key(&self, path: &str) -> Option<Span> {
        self.keys.get(path).map(|r| Span::new(self.file, r.clone()))
    }

    /// The span of the value at `path`, falling back to its key.
    pub fn value(&self, path: &str) -> Option<Span> {
        self.values
            .get(path)
            .map(|r| Span::new(self.file, r.clone()))
            .or_else(|| self.key(path))
    }

    /// Keys written twice in one map or struct (path, span of the second), in file order.
    pub fn duplicates(&self) -> Vec<(String, Span)> {
        self.duplicates
            .iter()
            .map(|(p, r)| (p.clone(), Span::new(self.file, r.clone())))
            .collect()
    }

    /// The first of the paths that is written in the file (a field left out takes its default
    /// and has no span of its own; the caller then points at the enclosing entry).
    pub fn first(&self, paths: &[&str]) -> Option<Span> {
        paths.iter().find_map(|p| self.value(p))
    }

    fn walk(&mut self, t: &[Token], pos: &mut usize, path: &str, depth: usize) {
        let Some(tok) = t.get(*pos) else { return };
        if depth > 64 {
            // Past the depth limit tokens are skipped one by one: every call must consume at
            // least one, or the caller's loop would spin on the same token forever (a fuzzer
            // found that hang with 100 nested `{`).
            *pos += 1;
            return;
        }
        match tok.kind {
            Kind::Open('(') | Kind::Open('[') | Kind::Open('{') => {
                let is_map = tok.kind == Kind::Open('{');
                *pos += 1;
                let mut index = 0;
                while let Some(tok) = t.get(*pos) {
                    if let Kind::Close(_) = tok.kind {
                        *pos += 1;
                        break;
                    }
                    if tok.kind == Kind::Comma {
                        *pos += 1;
                        continue;
                    }
                    let is_field = !is_map
                        && tok.kind == Kind::Ident
                        && matches!(t.get(*pos + 1), Some(n) if n.kind == Kind::Colon);
                    let key_is_string = is_map && tok.kind == Kind::Str;
                    if is_field || key_is_string {
                        let name = tok.text.clone();
                        let mut child = join(path, &name);
                        if self.keys.contains_key(&child) {
                            self.duplicates.push((child.clone(), tok.range.clone()));
                            // Its own fields are not duplicates of the first entry's.
                            child.push_str("#again");
                        } else {
                            self.keys.insert(child.clone(), tok.range.clone());
                        }
                        *pos += 2;
                        let vstart = t.get(*pos).map(|v| v.range.start);
                        self.walk(t, pos, &child, depth + 1);
                        if let (Some(vs), Some(prev)) = (vstart, t.get(pos.saturating_sub(1))) {
                            self.values.insert(child, vs..prev.range.end);
                        }
                    } else {
                        let child = join(path, &index.to_string());
                        self.walk(t, pos, &child, depth + 1);
                        if is_map && matches!(t.get(*pos), Some(c) if c.kind == Kind::Colon) {
                            *pos += 1;
                            self.walk(t, pos, &child, depth + 1);
                        }
                        index += 1;
                    }
                }
            }
            Kind::Ident => {
                *pos += 1;
                // A named struct or enum variant with contents: `Some(...)`, `File("x")`.
                if matches!(t.get(*pos), Some(n) if matches!(n.kind, Kind::Open(_))) {
                    self.walk(t, pos, path, depth + 1);
                }
            }
            _ => *pos += 1,
        }
    }
}

fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_string()
    } else {
        format!("{path}/{name}")
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Ident,
    Str,
    Other,
    Open(char),
    Close(char),
    Colon,
    Comma,
}

#[derive(Clone, Debug)]
struct Token {
    kind: Kind,
    /// The identifier, or the string's contents.
    text: String,
    range: Range<usize>,
}

fn tokenize(text: &str) -> Vec<Token> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let start = i;
        match c {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let mut depth = 0usize;
                while i < bytes.len() {
                    if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'*') {
                        depth += 1;
                        i += 2;
                    } else if bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/') {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
            }
            b'"' => {
                i += 1;
                let mut s = String::new();
                while i < bytes.len() && bytes[i] != b'"' {
                    if bytes[i] == b'\\' {
                        i += 1;
                    }
                    if let Some(ch) = text.get(i..).and_then(|r| r.chars().next()) {
                        s.push(ch);
                        i += ch.len_utf8();
                    } else {
                        i += 1;
                    }
                }
                i += 1;
                out.push(Token {
                    kind: Kind::Str,
                    text: s,
                    range: start..i.min(bytes.len()),
                });
            }
            b'r' if matches!(bytes.get(i + 1), Some(b'#') | Some(b'"')) => {
                // Raw string r#"..."#.
                let mut j = i + 1;
                let mut hashes = 0;
                while bytes.get(j) == Some(&b'#') {
                    hashes += 1;
                    j += 1;
                }
                j += 1;
                let body_start = j;
                let closing: String = std::iter::once('"')
                    .chain(std::iter::repeat_n('#', hashes))
                    .collect();
                let end = text
                    .get(j..)
                    .and_then(|r| r.find(&closing))
                    .map_or(bytes.len(), |e| j + e);
                i = (end + closing.len()).min(bytes.len());
                out.push(Token {
                    kind: Kind::Str,
                    text: text.get(body_start..end).unwrap_or_default().to_string(),
                    range: start..i,
                });
            }
            b'(' | b'[' | b'{' => {
                i += 1;
                out.push(tok(Kind::Open(c as char), start..i));
            }
            b')' | b']' | b'}' => {
                i += 1;
                out.push(tok(Kind::Close(c as char), start..i));
            }
            b':' => {
                i += 1;
                out.push(tok(Kind::Colon, start..i));
            }
            b',' => {
                i += 1;
                out.push(tok(Kind::Comma, start..i));
            }
            c if c.is_ascii_alphabetic() || c == b'_' => {
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                out.push(Token {
                    kind: Kind::Ident,
                    text: text[start..i].to_string(),
                    range: start..i,
                });
            }
            c if c.is_ascii_whitespace() => i += 1,
            _ => {
                i += 1;
                while i < bytes.len() && !text.is_char_boundary(i) {
                    i += 1;
                }
                out.push(tok(Kind::Other, start..i));
            }
        }
    }
    out
}

fn tok(kind: Kind, range: Range<usize>) -> Token {
    Token {
        kind,
        text: String::new(),
        range,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_keys_values_and_duplicates() {
        let text = "Effect(\n  name: \"x\",\n  fragment: Glsl(\"void main() {}\"),\n  textures: { \"a\": (unit: 0), \"b\": (unit: 1), \"a\": (unit: 2) },\n)";
        let l = Locator::new(text, 0);
        let v = l.value("fragment").map(|s| &text[s.range]);
        assert_eq!(v, Some("Glsl(\"void main() {}\")"));
        let k = l.key("textures/b").map(|s| &text[s.range]);
        assert_eq!(k, Some("\"b\""));
        assert_eq!(
            l.value("textures/b/unit").map(|s| &text[s.range]),
            Some("1")
        );
        assert_eq!(l.duplicates().len(), 1);
    }
}
