//! One error type for the whole pipeline, in the shape of the `exr` crate's: a few kinds, each
//! with a message that names the file and the problem, so the CLI can print one line and pick an
//! exit code (1 for bad input, 2 for bad usage, never a panic).

use std::borrow::Cow;
use std::fmt;
use std::path::Path;

/// What went wrong, grouped by who has to act on it.
#[derive(Debug)]
pub enum Error {
    /// The input is valid but uses something lightrig does not read (a projection, a channel layout).
    Unsupported(Cow<'static, str>),
    /// The input is broken, inconsistent or outside the configured limits.
    Invalid(Cow<'static, str>),
    /// Reading or writing a file failed.
    Io(std::io::Error),
    /// The command's arguments alone ask for what cannot be, whatever its files hold: an option
    /// of one method with another, an output named for no format lightrig writes.
    Usage(Cow<'static, str>),
}

/// Result of the pipeline's fallible steps.
pub type Result<T> = std::result::Result<T, Error>;

/// A fallible step that returns nothing.
pub type UnitResult = Result<()>;

impl Error {
    /// A broken or out-of-limits input.
    pub fn invalid(message: impl Into<Cow<'static, str>>) -> Self {
        Error::Invalid(message.into())
    }

    /// A valid input that lightrig cannot use.
    pub fn unsupported(message: impl Into<Cow<'static, str>>) -> Self {
        Error::Unsupported(message.into())
    }

    /// A request that cannot be met, however good the input.
    pub fn usage(message: impl Into<Cow<'static, str>>) -> Self {
        Error::Usage(message.into())
    }

    /// The same error with the offending file's path in front, as `path: problem`.
    pub fn in_file(self, path: &Path) -> Self {
        let name = path.display();
        match self {
            Error::Unsupported(m) => Error::Unsupported(format!("{name}: {m}").into()),
            Error::Invalid(m) => Error::Invalid(format!("{name}: {m}").into()),
            Error::Io(e) => Error::Io(std::io::Error::new(e.kind(), format!("{name}: {e}"))),
            Error::Usage(m) => Error::Usage(format!("{name}: {m}").into()),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Unsupported(m) => write!(f, "unsupported: {m}"),
            Error::Invalid(m) | Error::Usage(m) => write!(f, "{m}"),
            Error::Io(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Io(e) => Some(e),
            _ => None,
        }
    }
}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Error::Io(e)
    }
}
