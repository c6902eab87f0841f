use std::path::{Path, PathBuf};

/// A scenario that cannot be used, with enough context for the user to fix it:
/// the file, the line when the parser knows it, the field and what is wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", describe(file, line, field, problem))]
pub struct ConfigError {
    /// The file the error is in.
    pub file: PathBuf,
    /// Its line, when the parser knows it.
    pub line: Option<usize>,
    /// The field, as a dotted TOML path.
    pub field: String,
    /// What is wrong with it.
    pub problem: String,
}

impl ConfigError {
    /// An error in `file` at `field`.
    pub fn new(file: &Path, field: impl Into<String>, problem: impl Into<String>) -> Self {
        Self {
            file: file.to_path_buf(),
            line: None,
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// Turns a TOML parse or type error into a [`ConfigError`], locating the line from the
    /// parser's byte span and the field from the message (`missing field `x``, `unknown field `x``).
    pub fn from_toml(file: &Path, text: &str, error: &toml::de::Error) -> Self {
        let line = error
            .span()
            .map(|span| text[..span.start.min(text.len())].matches('\n').count() + 1);
        let message = error.message().trim().to_string();
        let field = backticked(&message)
            .filter(|_| message.contains("field"))
            .or_else(|| line.and_then(|l| key_on_line(text, l)))
            .unwrap_or_else(|| "(syntax)".to_string());
        Self {
            file: file.to_path_buf(),
            line,
            field,
            problem: message,
        }
    }
}

fn backticked(message: &str) -> Option<String> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(message[start..start + len].to_string())
}

fn key_on_line(text: &str, line: usize) -> Option<String> {
    let content = text.lines().nth(line - 1)?;
    let key = content.split('=').next()?.trim();
    (!key.is_empty() && !key.starts_with('[') && content.contains('=')).then(|| key.to_string())
}

/// `FILE[:LINE]: field `F`: PROBLEM`, or `--flag: PROBLEM` for a command-line override,
/// which is the command line's value, not the file's.
fn describe(file: &Path, line: &Option<usize>, field: &str, problem: &str) -> String {
    if field.starts_with("--") {
        return format!("{field}: {problem}");
    }
    let at = line.map_or(String::new(), |l| format!(":{l}"));
    format!("{}{at}: field `{field}`: {problem}", file.display())
}
