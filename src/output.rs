//! Atomic file output. Every file is written to a temporary file beside its target and flushed
//! to disk, then renamed over the target, so a failure or a kill at any moment leaves either the
//! old file or the complete new one, never a half-written file. The files one command writes
//! (a rig in several formats, their side files, an overlay) go together as a [`FileSet`]:
//! nothing is renamed into place until every one of them is staged, so a failure on any of
//! them writes none. Some may be streams — standard output (`-`), or a device or pipe such as
//! `/dev/null` or a FIFO, which a rename would replace rather than write to — written once the
//! files are staged and before they land, so that a failing stream (a full disk behind `>`)
//! writes none of them either. A set also knows the files its command read, and writes over
//! none of them: `-o sunrise.exr` for `-o sunrise.json`, or a residual image named like the map
//! it came from, would otherwise replace the artist's HDRI with a rig.

use crate::error::{Error, Result};
use crate::stdio;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Files written together, all or none (module notes). Renamed into place in the order they
/// were added, so side files added before their main file land before it.
#[derive(Default)]
pub struct FileSet {
    files: Vec<(PathBuf, Vec<u8>)>,
    streams: Vec<(PathBuf, Vec<u8>)>,
    inputs: Vec<PathBuf>,
}

impl FileSet {
    /// A set that writes over none of `inputs` (module notes).
    pub fn reading(inputs: &[&Path]) -> Self {
        FileSet { inputs: inputs.iter().map(|p| p.to_path_buf()).collect(), ..FileSet::default() }
    }

    /// Adds a file, or a stream ([`stdio::is_stream`]); one added again, by this path or
    /// another to the same place (`./a.json` for `a.json`), keeps its place and takes the new
    /// bytes.
    pub fn add(&mut self, path: &Path, bytes: Vec<u8>) {
        let list = if stdio::is_stream(path) { &mut self.streams } else { &mut self.files };
        match list.iter_mut().find(|(p, _)| place(p) == place(path)) {
            Some(file) => file.1 = bytes,
            None => list.push((path.to_path_buf(), bytes)),
        }
    }

    /// Whether `path` is one of the files this set's command read.
    pub fn is_input(&self, path: &Path) -> bool {
        self.inputs.iter().any(|input| replaces(path, input))
    }

    /// Stages every file, then writes each stream, then renames each file over its target, and
    /// returns what it wrote: the files in order, then the streams. If any file cannot be
    /// staged, or a stream cannot be written, every staged file is removed and no target is
    /// touched. A rename within one folder fails only if the folder changes underfoot; the
    /// files renamed before it then stay.
    pub fn commit(self) -> Result<Vec<PathBuf>> {
        let inputs: Vec<&Path> = self.inputs.iter().map(PathBuf::as_path).collect();
        for (path, _) in &self.files {
            check_target(path, &inputs)?;
        }
        let mut staged: Vec<(PathBuf, &Path)> = Vec::with_capacity(self.files.len());
        let unstage = |staged: &[(PathBuf, &Path)]| {
            for (tmp, _) in staged {
                let _ = std::fs::remove_file(tmp);
            }
        };
        for (path, bytes) in &self.files {
            match stage(path, bytes) {
                Ok(tmp) => staged.push((tmp, path)),
                Err(e) => {
                    unstage(&staged);
                    return Err(e);
                }
            }
        }
        if let Err(e) = self.streams.iter().try_for_each(|(path, bytes)| stdio::write_stream(path, bytes)) {
            unstage(&staged);
            return Err(e);
        }
        let mut staged = staged.into_iter();
        while let Some((tmp, path)) = staged.next() {
            if let Err(e) = std::fs::rename(&tmp, path) {
                for (tmp, _) in std::iter::once((tmp, path)).chain(staged) {
                    let _ = std::fs::remove_file(tmp);
                }
                return Err(Error::from(e).in_file(path));
            }
        }
        Ok(self.files.into_iter().chain(self.streams).map(|(path, _)| path).collect())
    }
}

/// Refuses a target whose folder is missing, or is a file or under one, that is itself a
/// folder or that is one of the command's `inputs`. [`FileSet::commit`] checks every target
/// before it stages any; a command may check first, before its work.
pub fn check_target(path: &Path, inputs: &[&Path]) -> Result<()> {
    if stdio::is_stream(path) {
        return Ok(());
    }
    let folder = folder_of(path);
    if let Some(file) = file_in_the_way(folder) {
        return Err(Error::invalid(format!("{} is a file, not a folder", file.display())).in_file(path));
    }
    if !folder.is_dir() {
        return Err(Error::invalid(format!("output folder {} does not exist", folder.display())).in_file(path));
    }
    not_a_folder(path)?;
    if let Some(input) = inputs.iter().find(|input| replaces(path, input)) {
        return Err(Error::invalid(format!("would write over the input {}: name the output otherwise", input.display())).in_file(path));
    }
    Ok(())
}

/// The file that stands where `dir`, or a folder above it, would be: its nearest ancestor that
/// exists, when that is no folder.
pub fn file_in_the_way(dir: &Path) -> Option<&Path> {
    dir.ancestors().find(|a| a.exists()).filter(|a| !a.is_dir())
}

/// Refuses a target that is a folder, or is named as one (`out/`), before its extension is
/// asked for a format.
pub fn not_a_folder(path: &Path) -> Result<()> {
    let named_as_folder = path.as_os_str().as_encoded_bytes().ends_with(std::path::MAIN_SEPARATOR_STR.as_bytes());
    if path.is_dir() || named_as_folder {
        return Err(Error::invalid("is a folder, not a file: -o takes a file name (--out-dir a folder, for several maps)").in_file(path));
    }
    Ok(())
}

/// Whether `path` names a PNG: the one picture format lightrig writes (overlay, preview).
pub fn is_png(path: &Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("png"))
}

/// Whether `target` is `input`, or leads to the same file (through symbolic links, `..`).
fn replaces(target: &Path, input: &Path) -> bool {
    !stdio::is_dash(input) && target.canonicalize().is_ok_and(|target| input.canonicalize().is_ok_and(|input| input == target))
}

/// Where a file goes, whatever the path's spelling: its folder's canonical path and its name.
/// Two paths to one place would otherwise stage one temporary file twice and rename it once.
fn place(path: &Path) -> PathBuf {
    // `-` is the stream /dev/stdout names: given both, a rig would be written to it twice.
    let path = if stdio::is_dash(path) { Path::new("/dev/stdout") } else { path };
    match (folder_of(path).canonicalize(), path.file_name()) {
        (Ok(folder), Some(name)) => folder.join(name),
        _ => path.to_path_buf(),
    }
}

fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Writes `bytes` to a temporary file beside `path` and flushes it; returns the temporary's path.
fn stage(path: &Path, bytes: &[u8]) -> Result<PathBuf> {
    let name = path.file_name().ok_or_else(|| Error::invalid("output path has no file name").in_file(path))?;
    // The name's own bytes, not a lossy copy: two names that differ only in bytes that are not
    // UTF-8 must not share a temporary file.
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".lightrig-{}.tmp", std::process::id()));
    let tmp = folder_of(path).join(tmp_name);
    let result = (|| {
        let mut file = std::fs::File::create(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()
    })();
    result.map(|()| tmp.clone()).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::from(e).in_file(path)
    })
}

/// Encodes a linear Rec. 709 image as a float OpenEXR file (ZIP compression), top row first,
/// whose `chromaticities` say so, for readers that would otherwise assume their own primaries.
pub fn encode_exr(width: usize, height: usize, pixels: &[[f32; 3]]) -> Result<Vec<u8>> {
    use exr::prelude::{Compression, Encoding, Image, Layer, LayerAttributes, SpecificChannels, Vec2, WritableImage};
    let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
        let [r, g, b] = pixels[p.y() * width + p.x()];
        (r, g, b)
    });
    let mut layer = Layer::new((width, height), LayerAttributes::default(), Encoding::SMALL_LOSSLESS, channels);
    layer.encoding.compression = Compression::ZIP16;
    let mut bytes = std::io::Cursor::new(Vec::new());
    let mut image = Image::from_layer(layer);
    image.attributes.chromaticities = Some(crate::input::primaries::REC709.into());
    image.write().to_buffered(&mut bytes).map_err(|e| crate::Error::invalid(format!("could not encode OpenEXR: {e}")))?;
    Ok(bytes.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        names.sort();
        names
    }

    #[test]
    fn a_set_lands_whole_and_a_file_added_twice_keeps_the_last_bytes() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a.txt"), dir.path().join("b.txt"));
        std::fs::write(&a, b"old").unwrap();
        let mut files = FileSet::default();
        files.add(&a, b"first".to_vec());
        files.add(&b, b"b".to_vec());
        files.add(&a, b"second".to_vec());
        std::os::unix::fs::symlink(dir.path(), dir.path().join("here")).unwrap();
        files.add(&dir.path().join("here/a.txt"), b"third".to_vec()); // one place, spelt otherwise
        assert_eq!(files.commit().unwrap(), [a.clone(), b.clone()]);
        assert_eq!(std::fs::read(&a).unwrap(), b"third");
        assert_eq!(std::fs::read(&b).unwrap(), b"b");
        assert_eq!(names(dir.path()), ["a.txt", "b.txt", "here"], "no temporary file left");
    }

    #[test]
    fn names_that_differ_only_in_bytes_that_are_not_utf8_are_two_files() {
        use std::os::unix::ffi::OsStrExt;
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join(std::ffi::OsStr::from_bytes(b"\xff.txt")), dir.path().join(std::ffi::OsStr::from_bytes(b"\xfe.txt")));
        let mut files = FileSet::default();
        files.add(&a, b"a".to_vec());
        files.add(&b, b"b".to_vec());
        files.commit().unwrap();
        assert_eq!((std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap()), (b"a".to_vec(), b"b".to_vec()));
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2, "no temporary file left");
    }

    #[test]
    fn a_set_with_one_unwritable_file_writes_none() {
        let dir = tempfile::tempdir().unwrap();
        let (a, folder, missing) = (dir.path().join("a.txt"), dir.path().join("sub"), dir.path().join("no/b.txt"));
        std::fs::create_dir(&folder).unwrap();
        for blocked in [&folder, &missing] {
            let mut files = FileSet::default();
            files.add(&a, b"a".to_vec());
            files.add(blocked, b"b".to_vec());
            let error = files.commit().unwrap_err().to_string();
            assert!(error.contains(&blocked.display().to_string()), "{error}");
            assert_eq!(names(dir.path()), ["sub"], "nothing written for {}", blocked.display());
        }
    }
}
