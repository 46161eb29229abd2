//! `-` on the command line: standard input where a map or a rig is read, standard output where
//! one output is written, as in most Unix tools, so that lightrig fits in a pipe
//! (`lightrig extract - -o - < map.exr | jq .lights`).

use crate::error::{Error, Result};
use std::io::{Read, Write};
use std::path::Path;

/// The path that stands for standard input or output.
pub const DASH: &str = "-";

/// Whether `path` is [`DASH`].
pub fn is_dash(path: &Path) -> bool {
    path.as_os_str() == DASH
}

/// How `path` is named in messages: "standard input" for [`DASH`], else the path.
pub fn input_name(path: &Path) -> &Path {
    if is_dash(path) {
        Path::new("standard input")
    } else {
        path
    }
}

/// How an output `path` is named in messages: "standard output" for [`DASH`], else the path.
pub fn output_name(path: &Path) -> &Path {
    if is_dash(path) {
        Path::new("standard output")
    } else {
        path
    }
}

/// Every byte of the file at `path`, or of standard input for [`DASH`]. Errors name the file.
/// A stream (standard input, a FIFO, a device) is read no further than its first bytes when
/// they begin nothing lightrig reads or knows ([`crate::input::may_begin_a_known_file`]), so
/// that the error on them comes at once: `/dev/zero` given as a map was read until memory ran
/// out.
pub fn read(path: &Path) -> Result<Vec<u8>> {
    let bytes = if is_dash(path) {
        read_stream(std::io::stdin().lock())
    } else {
        match std::fs::metadata(path).map(|m| m.file_type()) {
            Ok(kind) if kind.is_dir() => return Err(Error::invalid("is a folder, not a file").in_file(path)),
            Ok(kind) if !kind.is_file() => std::fs::File::open(path).and_then(read_stream),
            _ => std::fs::read(path),
        }
    };
    bytes.map_err(|e| Error::from(e).in_file(input_name(path)))
}

/// How many bytes of a stream are read before deciding whether to read the rest: enough for
/// the longest way a written file begins (Mitsuba's, 71 bytes).
const FIRST_BYTES: u64 = 256;

fn read_stream(mut stream: impl Read) -> std::io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    (&mut stream).take(FIRST_BYTES).read_to_end(&mut bytes)?;
    if bytes.len() as u64 == FIRST_BYTES && crate::input::may_begin_a_known_file(&bytes) {
        stream.read_to_end(&mut bytes)?;
    }
    Ok(bytes)
}

/// Whether an output `path` is a stream, written as it is rather than replaced by a new file:
/// [`DASH`], or anything already there that is neither a file nor a folder (a device such as
/// `/dev/null` or `/dev/stdout`, a FIFO, a socket), through symbolic links.
pub fn is_stream(path: &Path) -> bool {
    is_dash(path) || std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

/// Whether what is written to the output `path` shows on a terminal: [`DASH`] when standard
/// output is one, or a terminal named by its path (`/dev/stdout`, `/dev/tty`).
pub fn is_terminal(path: &Path) -> bool {
    use std::io::IsTerminal;
    if is_dash(path) {
        return std::io::stdout().is_terminal();
    }
    // Only a character device can be a terminal, and opening a FIFO to ask would wait for its
    // reader; opening a device writes nothing to it.
    is_character_device(path) && std::fs::OpenOptions::new().write(true).open(path).is_ok_and(|out| out.is_terminal())
}

#[cfg(unix)]
fn is_character_device(path: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    std::fs::metadata(path).is_ok_and(|m| m.file_type().is_char_device())
}

#[cfg(not(unix))]
fn is_character_device(_: &Path) -> bool {
    false
}

/// Writes `bytes` to standard output, as [`write_stream`] does: `| head` is no error.
pub fn print(bytes: &[u8]) -> Result<()> {
    write_stream(Path::new("-"), bytes)
}

/// Writes `bytes` to the stream `path` ([`is_stream`]) and flushes it. A reader that closed
/// the pipe early (`| head`) wanted no more: that is not an error.
pub fn write_stream(path: &Path, bytes: &[u8]) -> Result<()> {
    let written = if is_dash(path) {
        let mut out = std::io::stdout().lock();
        out.write_all(bytes).and_then(|()| out.flush())
    } else {
        std::fs::OpenOptions::new().write(true).open(path).and_then(|mut out| out.write_all(bytes).and_then(|()| out.flush()))
    };
    match written {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::from(e).in_file(output_name(path))),
        _ => Ok(()),
    }
}
