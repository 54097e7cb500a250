//! The workspace's one way to read YAML that a user or a peer wrote: [`from_str`], and
//! [`read`] for its files.
//!
//! serde_yaml's scanner (libyaml) revisits every open flow collection (`[` or `{`) at each
//! token, so a document nested n deep costs time in n squared before serde's recursion limit
//! rejects it: 100,000 levels took 40-70 s. [`from_str`] first measures the nesting in one
//! pass and refuses a document deeper than [`MAX_DEPTH`], which no file of ours comes near.

use serde::de::{DeserializeOwned, Error as _};

/// The deepest flow nesting (`[` and `{` inside one another) a document may have; serde_yaml's
/// own recursion limit is 128 levels of any kind.
pub const MAX_DEPTH: usize = 64;

/// Parses `text` as YAML into `T`, as `serde_yaml::from_str` does, after refusing in linear
/// time a document whose flow collections nest deeper than [`MAX_DEPTH`].
pub fn from_str<T: DeserializeOwned>(text: &str) -> Result<T, serde_yaml::Error> {
    if let Some((line, column)) = too_deep(text) {
        return Err(serde_yaml::Error::custom(format!(
            "nested deeper than {MAX_DEPTH} levels at line {line} column {column}"
        )));
    }
    serde_yaml::from_str(text)
}

/// The largest YAML file [`read`] takes (64 MiB; the committed files are at most a few hundred
/// kB, a whole population file about 1 MB).
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// Reads the text file `path` as `std::fs::read_to_string` does, but refuses one larger than
/// [`MAX_FILE_BYTES`] (and reads no further), so that `--params /dev/zero` is an error, not
/// all of memory.
pub fn read(path: &std::path::Path) -> std::io::Result<String> {
    use std::io::Read;
    let mut text = String::new();
    std::fs::File::open(path)?
        .take(MAX_FILE_BYTES + 1)
        .read_to_string(&mut text)?;
    if text.len() as u64 > MAX_FILE_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("larger than {} MiB", MAX_FILE_BYTES >> 20),
        ));
    }
    Ok(text)
}

/// Where (1-based line and column) the flow nesting of `text` first passes [`MAX_DEPTH`], if
/// it does. Brackets inside quoted scalars and comments do not count; a quote opens a scalar
/// only at its start (after a space, a line start or one of `[{,:`), so the apostrophe of
/// `don't` does not. An unusual document can only be measured shallower than it is, and then
/// serde_yaml's own limit still applies.
fn too_deep(text: &str) -> Option<(usize, usize)> {
    #[derive(PartialEq)]
    enum In {
        Plain,
        Double,
        Single,
        Comment,
    }
    let (mut state, mut depth, mut line, mut column) = (In::Plain, 0usize, 1usize, 0usize);
    let (mut prev, mut escaped) = ('\n', false);
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        column += 1;
        if c == '\n' {
            (line, column) = (line + 1, 0);
        }
        let opens = prev.is_whitespace() || matches!(prev, '[' | '{' | ',' | ':');
        match state {
            In::Comment if c == '\n' => state = In::Plain,
            In::Double if escaped => escaped = false,
            In::Double if c == '\\' => escaped = true,
            In::Double if c == '"' => state = In::Plain,
            In::Single if c == '\'' && chars.peek() == Some(&'\'') => {
                chars.next();
                column += 1;
            }
            In::Single if c == '\'' => state = In::Plain,
            In::Plain => match c {
                '#' if prev.is_whitespace() => state = In::Comment,
                '"' if opens => state = In::Double,
                '\'' if opens => state = In::Single,
                '[' | '{' => {
                    depth += 1;
                    if depth > MAX_DEPTH {
                        return Some((line, column));
                    }
                }
                ']' | '}' => depth = depth.saturating_sub(1),
                _ => {}
            },
            _ => {}
        }
        prev = c;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_yaml::Value;

    fn nested(n: usize) -> String {
        format!("a: {}1{}\n", "[".repeat(n), "]".repeat(n))
    }

    #[test]
    fn nesting_up_to_the_limit_parses_and_one_more_is_refused_where_it_passes() {
        let v: Value = from_str(&nested(MAX_DEPTH)).unwrap();
        let mut inner = &v["a"];
        for _ in 0..MAX_DEPTH {
            inner = &inner[0];
        }
        assert_eq!(inner.as_u64(), Some(1));
        let e = from_str::<Value>(&nested(MAX_DEPTH + 1)).unwrap_err().to_string();
        // "a: " is 3 columns; the 65th bracket is column 68.
        assert_eq!(e, "nested deeper than 64 levels at line 1 column 68");
        let e = from_str::<Value>(&format!("x: 1\n{}", "{b: ".repeat(100_000))).unwrap_err();
        assert!(e.to_string().contains("line 2 column 257"), "{e}");
    }

    #[test]
    fn brackets_in_quotes_and_comments_do_not_count() {
        let deep = "[".repeat(200);
        for text in [
            format!("a: \"{deep}\"\n"),
            format!("a: \"x \\\" {deep}\"\n"), // an escaped quote stays inside
            format!("a: '{deep}'\n"),
            format!("a: 'it''s {deep}'\n"), // '' is a quote inside single quotes
            format!("a: 1 # {deep}\nb: 2\n"),
            format!("a: [\"{deep}\", '{deep}']\n"),
        ] {
            let v: Value = from_str(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
            assert!(v.get("a").is_some(), "{text}");
        }
        // The apostrophe of a plain scalar opens nothing: the brackets after it still count.
        let e = from_str::<Value>(&format!("a: don't\nb: {}\n", nested(100))).unwrap_err();
        assert!(e.to_string().contains("nested deeper"), "{e}");
        // A '#' inside a word is not a comment.
        let e = from_str::<Value>(&format!("a: x#y {}\n", "[".repeat(65))).unwrap_err();
        assert!(e.to_string().contains("nested deeper"), "{e}");
    }

    #[test]
    fn an_endless_file_is_refused_after_the_limit() {
        let e = read(std::path::Path::new("/dev/zero")).unwrap_err();
        assert_eq!(e.to_string(), "larger than 64 MiB");
        let e = read(std::path::Path::new("/does/not/exist")).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::NotFound);
    }

    #[test]
    fn errors_of_serde_yaml_are_unchanged() {
        #[derive(serde::Deserialize, Debug)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct S {
            seed: u64,
        }
        let e = from_str::<S>("sed: 1\n").unwrap_err().to_string();
        assert_eq!(e, serde_yaml::from_str::<S>("sed: 1\n").unwrap_err().to_string());
        assert_eq!(from_str::<S>("seed: 7\n").unwrap().seed, 7);
    }
}
