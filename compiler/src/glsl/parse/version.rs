//! The `#version` a stage declares and what it changes in lexing: the later keywords that
//! were ordinary identifiers in older GLSL (made macros), and Vulkan GLSL's 4.40/4.50 lexed as
//! 4.60 for glsl-lang's Vulkan types.

use std::borrow::Cow;

/// The text glsl-lang lexes: `#version 440`/`450` read as `460`, the first version whose
/// Vulkan types (`texture2D`, `sampler`) glsl-lang-pp 0.8 recognises, which Vulkan GLSL
/// tutorials write in 4.50. Same length, so every position stays where the user wrote it.
pub(super) fn vulkan_lexing(text: &str) -> Cow<'_, str> {
    let (number, es) = declared_version(text);
    if es || !(440..460).contains(&number) {
        return Cow::Borrowed(text);
    }
    let digits = number.to_string();
    let Some(directive) = text.find("version") else {
        return Cow::Borrowed(text);
    };
    match text[directive..].find(&digits) {
        Some(at) => {
            let at = directive + at;
            Cow::Owned(format!("{}460{}", &text[..at], &text[at + digits.len()..]))
        }
        None => Cow::Borrowed(text),
    }
}

/// The `#version` a source declares (number, ES), before it is preprocessed; 1.10 without one.
pub(super) fn declared_version(text: &str) -> (u32, bool) {
    text.lines()
        .find_map(|l| {
            let l = l
                .trim_start()
                .strip_prefix('#')?
                .trim_start()
                .strip_prefix("version")?;
            let mut words = l.split_whitespace();
            let number: u32 = words.next()?.parse().ok()?;
            let es = number == 100 || words.next() == Some("es");
            Some((number, es))
        })
        .unwrap_or((110, false))
}

/// A word glsl-lang 0.8 always reads as a keyword that earlier GLSL versions leave to the user
/// (`vec4 sample(vec2 uv)` in a 1.50 shader).
pub(super) struct LaterKeyword {
    word: &'static str,
    /// The first desktop and ES version that reserves it (`u32::MAX`: none does).
    desktop: u32,
    es: u32,
    /// A qualifier or type of GLSL 1.20–1.40 (ES 3.00) that a shader of an earlier version may
    /// still use as one through an extension (`GL_ARB_explicit_attrib_location`,
    /// `GL_EXT_gpu_shader4`): an identifier only where `used_as_qualifier` says it is not used so.
    qualifier: bool,
}

pub(super) const LATER_KEYWORDS: &[LaterKeyword] = &[
    LaterKeyword {
        word: "sample",
        desktop: 400,
        es: 320,
        qualifier: false,
    },
    LaterKeyword {
        word: "patch",
        desktop: 400,
        es: 320,
        qualifier: false,
    },
    LaterKeyword {
        word: "subroutine",
        desktop: 400,
        es: u32::MAX,
        qualifier: false,
    },
    LaterKeyword {
        word: "precise",
        desktop: 400,
        es: 320,
        qualifier: false,
    },
    LaterKeyword {
        word: "coherent",
        desktop: 420,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "restrict",
        desktop: 420,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "readonly",
        desktop: 420,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "writeonly",
        desktop: 420,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "buffer",
        desktop: 430,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "shared",
        desktop: 430,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "resource",
        desktop: u32::MAX,
        es: u32::MAX,
        qualifier: false,
    },
    LaterKeyword {
        word: "centroid",
        desktop: 120,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "smooth",
        desktop: 130,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "flat",
        desktop: 130,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "noperspective",
        desktop: 130,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "layout",
        desktop: 140,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "uint",
        desktop: 130,
        es: 300,
        qualifier: true,
    },
];

/// Whether `word` is written as a qualifier or type somewhere in the text (`layout(…)`,
/// `flat in`, `uint n`, through an extension), so that it must stay a keyword even in a version
/// that does not reserve it. An identifier is never followed by another word or by `(` for
/// `layout`.
pub(super) fn used_as_qualifier(text: &str, word: &str) -> bool {
    let code = without_comments(text);
    let mut rest = code.as_str();
    while let Some(at) = rest.find(word) {
        let before = rest[..at].chars().next_back();
        let after = &rest[at + word.len()..];
        rest = after;
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_')
            || after
                .chars()
                .next()
                .is_some_and(|c| c.is_alphanumeric() || c == '_')
        {
            continue;
        }
        let next = after.trim_start();
        let starts_word = next
            .chars()
            .next()
            .is_some_and(|c| c.is_alphabetic() || c == '_');
        if starts_word || (word == "layout" && next.starts_with('(')) {
            return true;
        }
    }
    false
}

/// The text with its comments blanked out (each comment becomes one space).
pub(super) fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find('/') {
        out.push_str(&rest[..at]);
        let tail = &rest[at..];
        if let Some(line) = tail.strip_prefix("//") {
            out.push(' ');
            rest = line.find('\n').map_or("", |n| &line[n..]);
        } else if let Some(block) = tail.strip_prefix("/*") {
            out.push(' ');
            rest = block.find("*/").map_or("", |n| &block[n + 2..]);
        } else {
            out.push('/');
            rest = &tail[1..];
        }
    }
    out.push_str(rest);
    out
}

/// The later keywords that the shader's `#version` leaves as identifiers; each is read as
/// `NAME_` (a macro given to the preprocessor, so spans stay on the user's text).
pub(super) fn later_keywords(text: &str, (number, es): (u32, bool)) -> Vec<&'static str> {
    LATER_KEYWORDS
        .iter()
        .filter(|k| number < if es { k.es } else { k.desktop })
        .filter(|k| !k.qualifier || !used_as_qualifier(text, k.word))
        .map(|k| k.word)
        // A macro for each costs the preprocessor; only words the text (or an include) may use.
        .filter(|word| text.contains(*word) || text.contains("include"))
        .collect()
}
