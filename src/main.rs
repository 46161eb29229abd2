//! The `lightrig` binary: parse, run, map the outcome to an exit code (0 success, 1 bad input,
//! 2 bad usage: clap's own, and the pipeline's `Error::Usage`, said as clap says them).

use clap::{CommandFactory, FromArgMatches};
use indicatif::{ProgressBar, ProgressStyle};
use lightrig::batch::{self, MemoryBudget};
use lightrig::cli::{Cli, Command, CompareArgs, ExportArgs, ExtractArgs, InfoArgs, MapArgs, Target, WriterArgs};
use lightrig::input::{self, primaries::Primaries, LoadOptions, Loaded};
use lightrig::metrics::Cases;
use lightrig::output::FileSet;
use lightrig::pipeline::{self, Budget, Params};
use lightrig::report::{self, BatchMap};
use lightrig::rig::Rig;
use lightrig::{exporters, stdio, Error, Result};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

fn main() -> ExitCode {
    let mut lightrig = <Cli as CommandFactory>::command();
    let matches = lightrig.get_matches_mut();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.format(&mut lightrig).exit());
    let outcome = options_fit(&cli.command).and_then(|()| match &cli.command {
        Command::Extract(args) if args.out_dir.is_some() => extract_batch(&cli, args),
        Command::Extract(args) => extract(&cli, args),
        Command::Export(args) => export(&cli, args),
        Command::Compare(args) => compare(&cli, args),
        Command::Info(args) => info(args),
        Command::Completions(args) => {
            let mut script = Vec::new();
            clap_complete::generate(args.shell, &mut <Cli as CommandFactory>::command(), "lightrig", &mut script);
            stdio::print(&script)
        }
    });
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        // Said as clap says its own usage errors: with the command's usage line, exit code 2.
        Err(Error::Usage(message)) => {
            let name = matches.subcommand_name().expect("clap requires a subcommand");
            let command = lightrig.find_subcommand_mut(name).expect("a subcommand of lightrig");
            command.error(clap::error::ErrorKind::ArgumentConflict, message).exit()
        }
        Err(e) => {
            eprintln!("lightrig: error: {e}");
            ExitCode::from(1)
        }
    }
}

/// Refuses, before any file is read, maps their outputs' destination cannot take and options
/// the methods asked for do not use.
fn options_fit(command: &Command) -> Result<()> {
    match command {
        Command::Extract(args) => {
            destinations_fit(args).and_then(|()| pipeline::sis_only(&[args.method], args.epsilon.is_some(), args.lambda))
        }
        Command::Compare(args) => pipeline::sis_only(&args.methods, false, args.lambda),
        _ => Ok(()),
    }
}

/// Refuses maps their outputs' destination cannot take: several for -o, and for --out-dir
/// standard input, or two maps of one name, whose outputs there would be the same files.
fn destinations_fit(args: &ExtractArgs) -> Result<()> {
    let Some(dir) = &args.out_dir else {
        return match args.maps.len() {
            1 => Ok(()),
            _ => Err(Error::usage("several maps need --out-dir DIR, where each map's outputs are named after it: -o is for one map")),
        };
    };
    if args.maps.iter().any(|map| stdio::is_dash(map)) {
        return Err(Error::usage("batch mode reads maps from files, not - (standard input): give the map's path"));
    }
    let mut seen = std::collections::HashMap::new();
    for map in &args.maps {
        if let Some(other) = seen.insert(map.file_stem(), map) {
            return Err(Error::usage(format!(
                "{} and {} would write the same files in {}: batch mode names each map's outputs after its file",
                other.display(),
                map.display(),
                dir.display()
            )));
        }
    }
    Ok(())
}

/// What runs, on stderr: a spinner naming the stage when stderr is a terminal, else with
/// `--verbose` a line per stage with the seconds since the start.
struct Progress {
    bar: Option<ProgressBar>,
    verbose: bool,
    start: std::time::Instant,
}

impl Progress {
    fn new(cli: &Cli) -> Self {
        Self::drawn(cli, ProgressBar::new_spinner, "{spinner} {msg} {elapsed}")
    }

    /// A bar of `total` maps, for batch mode: how many are done.
    fn of_maps(cli: &Cli, total: usize) -> Self {
        Self::drawn(cli, || ProgressBar::new(total as u64), "{bar:30} {pos}/{len} maps {elapsed}")
    }

    fn drawn(cli: &Cli, bar: impl FnOnce() -> ProgressBar, template: &str) -> Self {
        let bar = (!cli.quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = bar();
            bar.set_style(ProgressStyle::with_template(template).expect("valid template"));
            bar.enable_steady_tick(Duration::from_millis(100));
            bar
        });
        Progress { bar, verbose: cli.verbose, start: std::time::Instant::now() }
    }

    /// One more map done; with `--verbose`, a line saying so.
    fn done(&self, line: impl FnOnce() -> String) {
        if let Some(bar) = &self.bar {
            bar.inc(1);
        }
        if self.verbose {
            match &self.bar {
                Some(bar) => bar.suspend(|| eprintln!("{}", line())),
                None => eprintln!("{}", line()),
            }
        }
    }

    fn stage(&self, name: &str) {
        if let Some(bar) = &self.bar {
            bar.set_message(name.to_string());
        } else if self.verbose {
            // When each stage starts, so that a log shows where the time went.
            eprintln!("lightrig: {:7.3} s  {name}", self.start.elapsed().as_secs_f64());
        }
    }

    /// Clears the spinner before the summary is printed.
    fn finish(self) {
        if let Some(bar) = self.bar {
            bar.finish_and_clear();
        }
    }
}

/// `picture` encoded as PNG, for the file at `path`.
fn png(picture: &image::RgbImage, path: &Path) -> Result<Vec<u8>> {
    let mut bytes = std::io::Cursor::new(Vec::new());
    picture
        .write_to(&mut bytes, image::ImageFormat::Png)
        .map_err(|e| Error::invalid(format!("could not encode {}: {e}", path.display())))?;
    Ok(bytes.into_inner())
}

/// `extract --measure`: the rig's metrics and preview render error against the map it came from.
fn errors_of(loaded: &Loaded, rig: &Rig) -> (lightrig::metrics::Metrics, f64) {
    let measured = lightrig::compare::measure(&loaded.map, rig);
    (measured.metrics, measured.render_error)
}

/// Refuses a picture's `path` (given with `option`) that does not end in .png, or is a stream.
fn png_named(option: &str, path: &Path) -> Result<()> {
    if stdio::is_stream(path) {
        Err(Error::usage(format!("{option} {}: the picture is written to a file (FILE.png), not to a stream", path.display())))
    } else if lightrig::output::is_png(path) {
        Ok(())
    } else {
        Err(Error::usage(format!("{option} {}: the picture is a PNG (FILE.png)", path.display())))
    }
}

/// The rig drawn on its map (`--overlay`, batch mode's `png`), encoded for `path`.
fn overlay_png(loaded: &Loaded, rig: &Rig, texels: &[Vec<u32>], path: &Path) -> Result<Vec<u8>> {
    png(&lightrig::overlay::draw(&loaded.map, rig, texels, lightrig::overlay::MAX_WIDTH), path)
}

fn load_options(args: &MapArgs) -> LoadOptions {
    LoadOptions {
        projection: args.projection,
        limits: input::Limits { max_pixels: args.max_pixels },
        layer: args.layer.clone(),
        primaries: args.primaries,
    }
}

fn params(args: &ExtractArgs) -> Params {
    Params {
        lambda: args.lambda,
        budget: match args.epsilon {
            Some(eps) => Budget::Epsilon(eps),
            None => Budget::Lights(args.lights),
        },
        sh_order: args.sh_order as usize,
        method: args.method,
    }
}

/// A map converted: the map, its rig, each light's texels and, from `--target-error`, what the
/// search found.
type Converted = (Loaded, Rig, Vec<Vec<u32>>, Option<String>);

/// Loads and converts one map, telling `stage` what runs.
fn rig_of(map: &Path, args: &ExtractArgs, stage: &(dyn Fn(&str) + Sync)) -> Result<Converted> {
    stage(&format!("reading {}", map.display()));
    let loaded = input::load(map, &load_options(&args.map))?;
    let (rig, texels, found) = match args.target_error {
        Some(target) => {
            let (n, (rig, texels, metrics)) =
                lightrig::compare::smallest_rig_below(&loaded, &params(args), target, stage).map_err(|e| e.in_file(map))?;
            let found = report::search_result(n, metrics.occlusion, target);
            (rig, texels, Some(found))
        }
        None => {
            let (rig, texels) = pipeline::extract_with_texels(&loaded, &params(args), stage).map_err(|e| e.in_file(map))?;
            (rig, texels, None)
        }
    };
    Ok((loaded, rig, texels, found))
}

fn extract(cli: &Cli, args: &ExtractArgs) -> Result<()> {
    // One map: `options_fit` sends several to --out-dir.
    let map = &args.maps[0];
    let targets = args.export.targets(&args.output)?;
    if let Some(path) = &args.overlay {
        png_named("--overlay", path)?;
    }
    // Where the outputs cannot go is known before the work.
    for path in targets.iter().map(|(path, _)| path).chain(&args.overlay) {
        lightrig::output::check_target(path, &[map])?;
    }
    if !cli.quiet {
        report_notes(&args.export.unread(&targets));
    }
    let progress = Progress::new(cli);
    let (loaded, rig, texels, found) = rig_of(map, args, &|name| progress.stage(name))?;
    // Drawn before anything is written, so that a failure writes nothing.
    let overlay = match &args.overlay {
        Some(path) => {
            progress.stage("drawing the overlay");
            Some((path, overlay_png(&loaded, &rig, &texels, path)?))
        }
        None => None,
    };
    drop(texels); // the overlay's alone, and a 4-byte index for every texel in a light
    let measured = args.measure.then(|| {
        progress.stage("measuring");
        errors_of(&loaded, &rig)
    });
    progress.stage("writing");
    let mut files = args.export.files(&rig, &targets, &[map])?;
    if let Some((path, png)) = overlay {
        files.add(path, png);
    }
    let written = files.commit()?;
    progress.finish();
    if !cli.quiet {
        eprint!("{}", report::summary(&rig, cli.verbose));
        if let Some(found) = found {
            eprintln!("{found}");
        }
        if let Some((metrics, render_error)) = &measured {
            eprint!("{}", report::errors(metrics, *render_error));
        }
        report_written(&written);
        report_notes(&notes(map, &loaded, &rig, &args.export, &targets));
    }
    Ok(())
}

/// What to say of a map's outputs after they are written: how its file was read
/// ([`Loaded::read_as`]), and the writers' notes (`WriterArgs::notes`).
fn notes(map: &Path, loaded: &Loaded, rig: &Rig, export: &WriterArgs, targets: &[Target]) -> Vec<String> {
    let read_as = loaded.read_as().map(|read| format!("note: {}: {read}", stdio::input_name(map).display()));
    read_as.chain(export.notes(rig, targets)).collect()
}

/// Refuses, before the work, a folder for `what` that is a file or would be made under one.
fn folder_can_be_made(dir: &Path, what: &str) -> Result<()> {
    match lightrig::output::file_in_the_way(dir) {
        Some(file) => Err(Error::invalid(format!("is a file, not a folder for {what}")).in_file(file)),
        None => Ok(()),
    }
}

/// `extract MAP... --out-dir DIR`: every map in parallel under the memory budget; a summary
/// table at the end; exit code 1 if any map failed.
fn extract_batch(cli: &Cli, args: &ExtractArgs) -> Result<()> {
    let dir = args.out_dir.as_deref().expect("batch mode has --out-dir");
    // The folder is made, as compare's is, when the first map's files are written.
    folder_can_be_made(dir, "the maps' outputs")?;
    let outputs_of = |map: &Path| -> Vec<PathBuf> {
        let stem = map.file_stem().unwrap_or_default();
        let named = |ext: &String| {
            let mut name = stem.to_os_string();
            name.push(format!(".{ext}"));
            dir.join(name)
        };
        args.formats.iter().map(named).collect()
    };
    // Each map's outputs are resolved once, and unknown formats and outputs over maps refused,
    // before any work (`destinations_fit` refused name clashes).
    let maps: Vec<&Path> = args.maps.iter().map(PathBuf::as_path).collect();
    let mut targets_of = std::collections::HashMap::new();
    for map in &maps {
        // A PNG is the overlay, which is drawn here rather than by a writer.
        let (overlays, outputs): (Vec<PathBuf>, Vec<PathBuf>) =
            outputs_of(map).into_iter().partition(|path| lightrig::output::is_png(path));
        let targets = args.export.targets(&outputs)?;
        // In a folder not yet made, no output can be a folder or an input.
        if dir.is_dir() {
            for path in targets.iter().map(|(path, _)| path).chain(&overlays) {
                lightrig::output::check_target(path, &maps)?;
            }
        }
        targets_of.insert(*map, (targets, overlays.into_iter().next()));
    }
    // Every map has the same formats, so what no output reads is said once.
    if let (false, Some((targets, _))) = (cli.quiet, targets_of.values().next()) {
        report_notes(&args.export.unread(targets));
    }
    let workers = args.jobs.or_else(|| std::thread::available_parallelism().ok()).map_or(1, std::num::NonZeroUsize::get);
    let budget = MemoryBudget::new(args.max_memory.saturating_mul(1 << 20));
    let progress = Progress::of_maps(cli, args.maps.len());
    let work = |map: &Path| -> Result<BatchMap> {
        let (targets, overlay) = &targets_of[map];
        let converted = rig_of(map, args, &|_| {}).and_then(|(loaded, rig, texels, found)| {
            let mut files = args.export.files(&rig, targets, &maps)?;
            if let Some(path) = overlay {
                files.add(path, overlay_png(&loaded, &rig, &texels, path)?);
            }
            drop(texels);
            std::fs::create_dir_all(dir).map_err(|e| Error::from(e).in_file(dir))?;
            files.commit()?;
            // What --target-error found, then the notes, after the table as extract says them.
            let searched = found.iter().map(|f| format!("{}: {f}", map.display()));
            let notes = searched.chain(notes(map, &loaded, &rig, &args.export, targets)).collect();
            let errors = args.measure.then(|| errors_of(&loaded, &rig));
            Ok((BatchMap { rig, notes, errors }, found))
        });
        progress.done(|| match &converted {
            Ok((_, found)) => format!("lightrig: done {}{}", map.display(), found.as_ref().map(|f| format!(" ({f})")).unwrap_or_default()),
            Err(_) => format!("lightrig: failed {}", map.display()),
        });
        converted.map(|(done, _)| done)
    };
    let outcomes = batch::run(&args.maps, workers, &budget, &|map| batch::estimate(map, &load_options(&args.map)), &work);
    progress.finish();
    let failed = outcomes.iter().filter(|o| o.result.is_err()).count();
    for outcome in &outcomes {
        if let Err(e) = &outcome.result {
            eprintln!("lightrig: error: {e}");
        }
    }
    if !cli.quiet {
        eprint!("{}", report::batch_table(&outcomes));
        for converted in outcomes.iter().filter_map(|o| o.result.as_ref().ok()) {
            report_notes(&converted.notes);
        }
    }
    if failed > 0 {
        return Err(Error::invalid(format!("{failed} of {} failed", report::count(outcomes.len(), "map"))));
    }
    Ok(())
}

fn export(cli: &Cli, args: &ExportArgs) -> Result<()> {
    let targets = args.export.targets(&args.output)?;
    let bytes = stdio::read(&args.rig)?;
    let rig = not_written(&bytes).and_then(|()| Rig::from_json(&bytes)).map_err(|e| e.in_file(stdio::input_name(&args.rig)))?;
    if !cli.quiet {
        report_notes(&args.export.unread(&targets));
    }
    // The map the rig was made from is kept too, where its path, as given to extract, leads from
    // here or from the rig's folder: a residual image beside an output could be named as it is.
    let map = rig.source.as_ref().map(|src| Path::new(&src.path)).filter(|map| !stdio::is_dash(map));
    let beside_the_rig = map.zip(args.rig.parent()).map(|(map, folder)| folder.join(map));
    let inputs: Vec<&Path> = [Some(args.rig.as_path()), map, beside_the_rig.as_deref()].into_iter().flatten().collect();
    let written = args.export.files(&rig, &targets, &inputs)?.commit()?;
    if !cli.quiet {
        if cli.verbose {
            eprint!("{}", report::lights(&rig));
        }
        report_written(&written);
        let edited = rig.edited_lights();
        let edits =
            (!edited.is_empty()).then(|| format!("note: {}: {}", stdio::input_name(&args.rig).display(), report::edited_lights(&edited)));
        report_notes(&args.export.notes(&rig, &targets).into_iter().chain(edits).collect::<Vec<_>>());
    }
    Ok(())
}

/// Refuses a file in a tool's format (lightrig's or another tool's), what `export` and `info` may
/// be handed in place of a rig file, saying so: read as a rig or a map, it would be "not JSON" or
/// "unknown magic bytes".
fn not_written(bytes: &[u8]) -> Result<()> {
    match exporters::recognise(bytes) {
        Some(recognised) => Err(Error::invalid(recognised.not_a_rig())),
        None => Ok(()),
    }
}

/// Notes on what was written ([`notes`], or the writers' alone for a rig), after it.
fn report_notes(notes: &[String]) {
    for note in notes {
        eprintln!("lightrig: {note}");
    }
}

/// A line for each file written, side files (the residual's image) included: they belong with
/// the file that names them.
fn report_written(written: &[PathBuf]) {
    for path in written {
        eprintln!("wrote {}", stdio::output_name(path).display());
    }
}

fn compare(cli: &Cli, args: &CompareArgs) -> Result<()> {
    folder_can_be_made(&args.output, "the report")?;
    let progress = Progress::new(cli);
    progress.stage(&format!("reading {}", args.map.display()));
    let loaded = input::load(&args.map, &load_options(&args.map_options))?;
    let base = Params { lambda: args.lambda, ..Params::default() };
    let cases = Cases { seed: args.occlusion_seed, count: args.occlusion_cases as usize };
    let report = lightrig::compare::compare(&loaded, &args.methods, &args.lights, &base, cases, args.soft, &|name| progress.stage(name))
        .map_err(|e| e.in_file(&args.map))?;
    progress.finish();
    std::fs::create_dir_all(&args.output).map_err(|e| Error::from(e).in_file(&args.output))?;
    let mut files = FileSet::reading(&[&args.map]);
    files.add(&args.output.join("report.json"), serde_json::to_vec_pretty(&report).expect("reports serialise"));
    files.add(&args.output.join("report.md"), report.markdown().into_bytes());
    files.add(&args.output.join("error.svg"), report.svg()?);
    for (name, picture) in [("contact.png", report.contact_sheet()), ("lights.png", report.lights_sheet())] {
        files.add(&args.output.join(name), png(&picture, Path::new(name))?);
    }
    files.commit()?;
    if !cli.quiet {
        eprint!("{}", report.markdown());
        eprintln!("wrote {}/report.json, report.md, error.svg, contact.png, lights.png", args.output.display());
    }
    Ok(())
}

/// How many times compare's preview size `info --preview` draws its one rig.
const PREVIEW_ZOOM: usize = 3;

fn info(args: &InfoArgs) -> Result<()> {
    let bytes = stdio::read(&args.map)?;
    let in_file = |e: Error| e.in_file(stdio::input_name(&args.map));
    not_written(&bytes).map_err(in_file)?;
    if input::is_json(&bytes) {
        return info_of_rig(args, &bytes);
    }
    if args.against.is_some() {
        return Err(in_file(Error::invalid("a map: --map measures a rig file against its map")));
    }
    let loaded = input::load_read(&args.map, &bytes, &load_options(&args.map_options))?;
    stdio::print(report::info(&loaded, args.lambda, args.spots).map_err(in_file)?.as_bytes())
}

/// `info RIG.json`: the rig, and with `--map` its errors.
fn info_of_rig(args: &InfoArgs, bytes: &[u8]) -> Result<()> {
    let m = &args.map_options;
    // How to read a map applies to the one --map names, if any; --lambda to none.
    let reading = [
        (m.projection.is_some(), "--projection"),
        (m.layer.is_some(), "--layer"),
        (m.primaries != Primaries::File, "--primaries"),
        (m.max_pixels != input::Limits::default().max_pixels, "--max-pixels"),
    ];
    let (reads_a_map, lambda) = (args.against.is_some(), [(args.lambda != 0.0, "--lambda")]);
    let in_file = |e: Error| e.in_file(stdio::input_name(&args.map));
    if let Some((_, option)) = reading.iter().filter(|_| !reads_a_map).chain(&lambda).find(|(given, _)| *given) {
        return Err(in_file(Error::invalid(format!("a rig file: {option} is for reading a map"))));
    }
    if stdio::is_dash(&args.map) && args.against.as_deref().is_some_and(stdio::is_dash) {
        return Err(in_file(Error::invalid("the rig came on standard input, so --map - has nothing left to read: give the map's path")));
    }
    let rig = Rig::from_json(bytes).map_err(in_file)?;
    let measured = args.against.as_deref().map(|map| measure_rig(args, &rig, map)).transpose()?;
    stdio::print((report::rig_info(&rig, &args.map, args.spots) + &measured.unwrap_or_default()).as_bytes())
}

/// What `info RIG --map MAP` adds, once `--preview`'s picture is written.
fn measure_rig(args: &InfoArgs, rig: &Rig, map: &Path) -> Result<String> {
    // Where the picture cannot go is known before the work.
    if let Some(path) = &args.preview {
        png_named("--preview", path)?;
        lightrig::output::check_target(path, &[map, &args.map])?;
    }
    let bytes = stdio::read(map)?;
    // Read as the rig's map was, unless told otherwise; a layer only of an OpenEXR file.
    let is_exr = input::Format::sniff(&bytes).is_ok_and(|f| f == input::Format::Exr);
    let m = &args.map_options;
    let options = LoadOptions {
        projection: m.projection.or(rig.source.as_ref().map(|s| s.projection)),
        layer: m.layer.clone().or(rig.source.as_ref().and_then(|s| s.layer.clone()).filter(|_| is_exr)),
        ..load_options(m)
    };
    let loaded = input::load_read(map, &bytes, &options)?;
    let measured = lightrig::compare::measure(&loaded.map, rig);
    if let Some(path) = &args.preview {
        let mut files = FileSet::reading(&[map, &args.map]);
        files.add(path, png(&measured.sheet(rig.lights.len(), PREVIEW_ZOOM), path)?);
        report_written(&files.commit()?);
    }
    let same_file = rig.source.as_ref().map(|s| s.sha256 == loaded.source.sha256);
    Ok(report::measured(map, same_file, &measured.metrics, measured.render_error))
}
