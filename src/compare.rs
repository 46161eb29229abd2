//! `lightrig compare`: every method at every light count on one map, measured with the same
//! metrics (crate::metrics), reported as JSON, Markdown, an SVG plot of error against light
//! count and two contact sheets: the preview renders with their error heatmaps, and each rig
//! drawn on the map.

use crate::error::{Error, Result};
use crate::input::Loaded;
use crate::methods::Method;
use crate::metrics::{Cases, Metrics, Reference};
use crate::pipeline::{Budget, Params, Prepared};
use crate::preview::{self, Image};
use crate::text;
use quick_xml::events::{BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::time::Instant;

/// One method at one light count.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// Method name.
    pub method: String,
    /// Lights asked for.
    pub lights_requested: usize,
    /// Lights made (every light the rig writes).
    pub lights: usize,
    /// The metrics.
    pub metrics: Metrics,
    /// Mean absolute error of the preview render over the reference's mean (crate::preview).
    pub render_error: f64,
    /// Seconds to make the rig.
    pub seconds: f64,
}

/// Size of the preview renders.
pub const PREVIEW: (usize, usize) = (96, 72);
/// Width, at most, of each rig's picture on the map in lights.png.
pub const OVERLAY_WIDTH: usize = 256;

/// A whole comparison.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// The map.
    pub map: String,
    /// Seconds to measure the map's side of the metrics.
    pub reference_seconds: f64,
    /// Seconds to make what the rigs share (in no row's seconds): the threshold and, for the
    /// seed method, the bright regions and the map's sides of its validation and descent.
    pub shared_seconds: f64,
    /// Whether the rigs' previews spread each light over its own texels (crate::preview).
    pub soft: bool,
    /// The occlusion cases measured with.
    pub cases: Cases,
    /// Every method × light count, each once: methods in the order given, counts ascending.
    pub rows: Vec<Row>,
    /// The preview renders: the reference, then each row's, in row order.
    #[serde(skip)]
    pub renders: Vec<Image>,
    /// Each row's rig drawn on the map ([`OVERLAY_WIDTH`] wide), in row order.
    #[serde(skip)]
    pub overlays: Vec<image::RgbImage>,
}

/// Runs every method at every light count on `loaded`, measuring occlusion over `cases` and
/// previewing the rigs with point lights or, `soft`, each light spread over its own texels.
/// `stage` is told what runs, rig by rig.
pub fn compare(
    loaded: &Loaded,
    methods: &[Method],
    counts: &[usize],
    base: &Params,
    cases: Cases,
    soft: bool,
    stage: &(dyn Fn(&str) + Sync),
) -> Result<Report> {
    if cases.count == 0 {
        return Err(Error::invalid("the occlusion metric needs at least one case"));
    }
    // Each method and count once: a repeat would only measure the same rig again.
    let methods: Vec<Method> = methods.iter().enumerate().filter(|&(i, m)| !methods[..i].contains(m)).map(|(_, &m)| m).collect();
    let mut counts = counts.to_vec();
    counts.sort_unstable();
    counts.dedup();
    stage("measuring the map");
    let start = Instant::now();
    let reference = Reference::with_cases(&loaded.map, cases);
    let pooled = preview::PooledMap::new(&loaded.map);
    let reference_image = preview::render_reference(&pooled, PREVIEW.0, PREVIEW.1);
    let reference_seconds = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let prepared = Prepared::new(loaded, base.lambda, &|_| {})?;
    if methods.contains(&Method::Sis) {
        prepared.share_seed_method(&|_| {});
    }
    let shared_seconds = start.elapsed().as_secs_f64();
    let mut rows = Vec::new();
    let mut renders = vec![reference_image.clone()];
    let mut overlays = Vec::new();
    for &method in &methods {
        for &n in &counts {
            let params = Params { method, budget: Budget::Lights(n), ..*base };
            stage(&format!(
                "rig {} of {}: {}, {}",
                rows.len() + 1,
                methods.len() * counts.len(),
                method.name(),
                crate::report::count(n, "light")
            ));
            let start = Instant::now();
            let (rig, texels) = prepared.extract_with_texels(&params, &|_| {})?;
            let seconds = start.elapsed().as_secs_f64();
            let (w, h) = PREVIEW;
            let image = if soft { preview::render_rig_soft(&rig, &pooled, &texels, w, h) } else { preview::render_rig(&rig, w, h) };
            rows.push(Row {
                method: method.name().into(),
                lights_requested: n,
                lights: rig.lights.len(),
                metrics: reference.measure(&rig),
                render_error: preview::relative_error(&image, &reference_image),
                seconds,
            });
            renders.push(image);
            overlays.push(crate::overlay::draw(&loaded.map, &rig, &texels, OVERLAY_WIDTH));
        }
    }
    Ok(Report { map: loaded.source.path.clone(), reference_seconds, shared_seconds, soft, cases, rows, renders, overlays })
}

/// One rig of any making measured as `compare` measures each of its rigs (`info RIG --map`).
pub struct Measured {
    /// Its metrics against the map over the published cases.
    pub metrics: Metrics,
    /// Its point-light preview's render error.
    pub render_error: f64,
    /// The map's reference render, then the rig's.
    renders: [Image; 2],
}

/// Measures `rig` against `map`.
pub fn measure(map: &crate::input::EnvMap, rig: &crate::rig::Rig) -> Measured {
    let (w, h) = PREVIEW;
    let (metrics, reference) =
        rayon::join(|| Reference::new(map).measure(rig), || preview::render_reference(&preview::PooledMap::new(map), w, h));
    let render = preview::render_rig(rig, w, h);
    Measured { metrics, render_error: preview::relative_error(&render, &reference), renders: [reference, render] }
}

impl Measured {
    /// A row of compare's contact sheet for this rig of `lights` lights: the reference render,
    /// the rig's (labelled with its occlusion error) and its error heatmap (labelled with the
    /// render error), each [`PREVIEW`] scaled `zoom` times.
    pub fn sheet(&self, lights: usize, zoom: usize) -> image::RgbImage {
        let titles = [(0, 1, "reference".to_string()), (1, 1, "rig".to_string()), (2, 1, "error".to_string())];
        let legend = format!("error: |render - reference|, {}", preview::heatmap_scale());
        let cell = (PREVIEW.0 * zoom, PREVIEW.1 * zoom);
        let mut sheet = Sheet::new(cell, 3, &titles, &row_titles(&[lights]), &legend);
        let [reference, render] = &self.renders;
        let white = white_of(reference);
        let zoomed = |rgb: Vec<[u8; 3]>| -> Vec<[u8; 3]> {
            (0..cell.0 * cell.1).map(|i| rgb[(i / cell.0 / zoom) * PREVIEW.0 + i % cell.0 / zoom]).collect()
        };
        sheet.put(0, 0, zoomed(grey(reference, white)));
        let cells = RigCells { render: zoomed(grey(render, white)), heatmap: zoomed(preview::heatmap(render, reference)) };
        cells.put(&mut sheet, 1, 0, self.metrics.occlusion, self.render_error);
        sheet.image
    }
}

/// The white point of a sheet's renders: twice the reference's mean.
fn white_of(reference: &Image) -> f32 {
    2.0 * reference.pixels.iter().sum::<f32>() / reference.pixels.len() as f32
}

/// A render as 8-bit sRGB grey, `white` at 1.
fn grey(image: &Image, white: f32) -> Vec<[u8; 3]> {
    preview::to_srgb(image, white).into_iter().map(|v| [v; 3]).collect()
}

/// A rig's two cells of a contact sheet: its render and its error heatmap.
struct RigCells {
    render: Vec<[u8; 3]>,
    heatmap: Vec<[u8; 3]>,
}

impl RigCells {
    /// Puts the render at column `col` labelled with the occlusion error, the heatmap beside it
    /// labelled with the render error.
    fn put(self, sheet: &mut Sheet, col: usize, row: usize, occlusion: f64, render_error: f64) {
        sheet.put(col, row, self.render);
        sheet.put(col + 1, row, self.heatmap);
        sheet.label(col, row, &format!("occ {:.2}%", 100.0 * occlusion), [0; 3], [255; 3]);
        sheet.label(col + 1, row, &format!("{:.2}%", 100.0 * render_error), [255; 3], [0; 3]);
    }
}

impl Report {
    /// The report as Markdown: one table per metric, methods down, light counts across.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# lightrig compare: {}\n", self.map);
        let counts = self.counts();
        let methods = self.methods();
        for (title, get) in METRICS {
            let _ = writeln!(s, "## {title} error (%)\n");
            let _ = write!(s, "| method |");
            for n in &counts {
                let _ = write!(s, " N={n} |");
            }
            let _ = writeln!(s, "\n|---|{}", "---|".repeat(counts.len()));
            for m in &methods {
                let _ = write!(s, "| {m} |");
                for &n in &counts {
                    match self.row(m, n) {
                        Some(r) => {
                            let _ = write!(s, " {:.2} |", 100.0 * get(r));
                        }
                        None => s.push_str(" – |"),
                    }
                }
                s.push('\n');
            }
            s.push('\n');
        }
        let _ = writeln!(s, "## Preview render error, time and energy\n");
        let _ = writeln!(s, "| method | N | lights | render error % | seconds | energy R | energy G | energy B |");
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        for r in &self.rows {
            let e = r.metrics.energy_ratio;
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:.2} | {:.3} | {:.4} | {:.4} | {:.4} |",
                r.method,
                r.lights_requested,
                r.lights,
                100.0 * r.render_error,
                r.seconds,
                e[0],
                e[1],
                e[2]
            );
        }
        let _ = writeln!(
            s,
            "\ncontact.png: one row per light count; the reference render, then each method's render \
             (labelled with its occlusion error) and its error heatmap (labelled with the render error; {}).",
            preview::heatmap_scale()
        );
        let _ = writeln!(
            s,
            "\nlights.png: one row per light count, one column per method in the order above; each rig \
             drawn on the map (its lights' texels outlined, a cross where each light points)."
        );
        if self.soft {
            let _ = writeln!(s, "\nThe rigs' previews are soft: each light spread over its own texels.");
        }
        if self.cases != Cases::PUBLISHED {
            let _ = writeln!(
                s,
                "\nOcclusion is measured over {} cases of seed {}, not the metric's own {}: another draw \
                 of the same distribution.",
                self.cases.count,
                self.cases.seed,
                Cases::PUBLISHED.count
            );
        }
        let _ = writeln!(
            s,
            "\nThe map's side of the metrics took {:.2} s; what the rigs share (the threshold, and the seed method's bright regions and map sides) {:.2} s, in no row's seconds.",
            self.reference_seconds, self.shared_seconds
        );
        s
    }

    fn counts(&self) -> Vec<usize> {
        let mut c: Vec<usize> = self.rows.iter().map(|r| r.lights_requested).collect();
        c.sort_unstable();
        c.dedup();
        c
    }

    fn methods(&self) -> Vec<String> {
        let mut m: Vec<String> = Vec::new();
        for r in &self.rows {
            if !m.contains(&r.method) {
                m.push(r.method.clone());
            }
        }
        m
    }

    fn row(&self, method: &str, n: usize) -> Option<&Row> {
        self.position(method, n).map(|i| &self.rows[i])
    }

    /// Index of the row of `method` at `n` lights, which is also its picture's in `overlays`
    /// and, after the reference, in `renders`.
    fn position(&self, method: &str, n: usize) -> Option<usize> {
        self.rows.iter().position(|r| r.method == method && r.lights_requested == n)
    }

    /// The contact sheet: a row per light count of reference | (render, heatmap) per method,
    /// titled with the method names and light counts; each render says its occlusion error and
    /// each heatmap the render error it shows.
    pub fn contact_sheet(&self) -> image::RgbImage {
        let counts = self.counts();
        let methods = self.methods();
        let reference = &self.renders[0];
        let white = white_of(reference);
        let titles: Vec<(usize, usize, String)> = std::iter::once((0, 1, "reference".to_string()))
            .chain(methods.iter().enumerate().map(|(k, m)| (1 + 2 * k, 2, m.clone())))
            .collect();
        let legend = format!("heatmaps: |render - reference|, {}", preview::heatmap_scale());
        let mut sheet = Sheet::new(PREVIEW, 1 + 2 * methods.len(), &titles, &row_titles(&counts), &legend);
        for (row, &n) in counts.iter().enumerate() {
            sheet.put(0, row, grey(reference, white));
            for (k, m) in methods.iter().enumerate() {
                if let Some(i) = self.position(m, n) {
                    let render = &self.renders[i + 1];
                    let cells = RigCells { render: grey(render, white), heatmap: preview::heatmap(render, reference) };
                    cells.put(&mut sheet, 1 + 2 * k, row, self.rows[i].metrics.occlusion, self.rows[i].render_error);
                }
            }
        }
        sheet.image
    }

    /// Where each method put its lights: a row per light count, a column per method, each the
    /// map with the rig drawn on it (crate::overlay).
    pub fn lights_sheet(&self) -> image::RgbImage {
        let counts = self.counts();
        let methods = self.methods();
        let cell = self.overlays.first().map_or((1, 1), |o| (o.width() as usize, o.height() as usize));
        let titles: Vec<(usize, usize, String)> = methods.iter().enumerate().map(|(k, m)| (k, 1, m.clone())).collect();
        let mut sheet = Sheet::new(cell, methods.len(), &titles, &row_titles(&counts), LIGHTS_LEGEND);
        for (row, &n) in counts.iter().enumerate() {
            for (col, m) in methods.iter().enumerate() {
                if let Some(i) = self.position(m, n) {
                    sheet.put(col, row, self.overlays[i].pixels().map(|p| p.0).collect());
                }
            }
        }
        sheet.image
    }

    /// Error against light count, one line per method, one panel per metric, log-log axes.
    pub fn svg(&self) -> Result<Vec<u8>> {
        self.write_svg().map_err(|e| Error::invalid(format!("could not write SVG: {e}")))
    }

    fn write_svg(&self) -> std::io::Result<Vec<u8>> {
        const PANEL: (f64, f64) = (360.0, 260.0);
        const MARGIN: f64 = 50.0;
        const COLOURS: [&str; 6] = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];
        let counts = self.counts();
        let methods = self.methods();
        let width = (PANEL.0 + MARGIN) * METRICS.len() as f64 + MARGIN;
        let height = PANEL.1 + 2.0 * MARGIN + 15.0 + 20.0 * methods.len() as f64;
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 1);
        let (ws, hs) = (format!("{width}"), format!("{height}"));
        w.write_event(Event::Start(BytesStart::new("svg").with_attributes([
            ("xmlns", "http://www.w3.org/2000/svg"),
            ("width", ws.as_str()),
            ("height", hs.as_str()),
            ("font-family", "sans-serif"),
            ("font-size", "12"),
        ])))?;
        let rect = |w: &mut Writer<Vec<u8>>, x: f64, y: f64, wd: f64, ht: f64| {
            let (x, y, wd, ht) = (format!("{x}"), format!("{y}"), format!("{wd}"), format!("{ht}"));
            w.write_event(Event::Empty(BytesStart::new("rect").with_attributes([
                ("x", x.as_str()),
                ("y", y.as_str()),
                ("width", wd.as_str()),
                ("height", ht.as_str()),
                ("fill", "white"),
                ("stroke", "#888"),
            ])))
        };
        let text = |w: &mut Writer<Vec<u8>>, x: f64, y: f64, t: &str, anchor: &str| -> std::io::Result<()> {
            let (x, y) = (format!("{x:.1}"), format!("{y:.1}"));
            w.write_event(Event::Start(BytesStart::new("text").with_attributes([
                ("x", x.as_str()),
                ("y", y.as_str()),
                ("text-anchor", anchor),
            ])))?;
            w.write_event(Event::Text(BytesText::new(t)))?;
            w.write_event(Event::End(BytesEnd::new("text")))
        };
        let lo_n = (*counts.first().unwrap_or(&1) as f64).log10();
        let hi_n = (*counts.last().unwrap_or(&2) as f64).log10().max(lo_n + 1e-9);
        for (p, (title, get)) in METRICS.iter().enumerate() {
            let x0 = MARGIN + p as f64 * (PANEL.0 + MARGIN);
            let y0 = MARGIN;
            rect(&mut w, x0, y0, PANEL.0, PANEL.1)?;
            text(&mut w, x0 + PANEL.0 / 2.0, y0 - 10.0, &format!("{title} error, % (log)"), "middle")?;
            let values: Vec<f64> = self.rows.iter().map(|r| (100.0 * get(r)).max(1e-4)).collect();
            let lo = values.iter().cloned().fold(f64::MAX, f64::min).log10().floor();
            let hi = values.iter().cloned().fold(f64::MIN, f64::max).log10().ceil().max(lo + 1.0);
            let px = |n: f64| x0 + 10.0 + (n.log10() - lo_n) / (hi_n - lo_n) * (PANEL.0 - 20.0);
            let py = |v: f64| y0 + PANEL.1 - 10.0 - (v.max(1e-4).log10() - lo) / (hi - lo) * (PANEL.1 - 20.0);
            for &n in &counts {
                text(&mut w, px(n as f64), y0 + PANEL.1 + 15.0, &format!("{n}"), "middle")?;
            }
            text(&mut w, x0 + PANEL.0 / 2.0, y0 + PANEL.1 + 32.0, "lights (log)", "middle")?;
            for decade in lo as i32..=hi as i32 {
                text(&mut w, x0 - 4.0, py(10f64.powi(decade)) + 4.0, &format!("{}", 10f64.powi(decade)), "end")?;
            }
            for (k, m) in methods.iter().enumerate() {
                let points: Vec<String> = counts
                    .iter()
                    .filter_map(|&n| self.row(m, n))
                    .map(|r| format!("{:.1},{:.1}", px(r.lights_requested as f64), py(100.0 * get(r))))
                    .collect();
                let points = points.join(" ");
                w.write_event(Event::Empty(BytesStart::new("polyline").with_attributes([
                    ("points", points.as_str()),
                    ("fill", "none"),
                    ("stroke", COLOURS[k % COLOURS.len()]),
                    ("stroke-width", "2"),
                ])))?;
            }
        }
        for (k, m) in methods.iter().enumerate() {
            let y = MARGIN + PANEL.1 + 55.0 + 20.0 * k as f64;
            let (x1, y1, x2) = (format!("{MARGIN}"), format!("{y}"), format!("{}", MARGIN + 30.0));
            w.write_event(Event::Empty(BytesStart::new("line").with_attributes([
                ("x1", x1.as_str()),
                ("y1", y1.as_str()),
                ("x2", x2.as_str()),
                ("y2", y1.as_str()),
                ("stroke", COLOURS[k % COLOURS.len()]),
                ("stroke-width", "2"),
            ])))?;
            text(&mut w, MARGIN + 36.0, y + 4.0, m, "start")?;
        }
        w.write_event(Event::End(BytesEnd::new("svg")))?;
        let mut out = w.into_inner();
        out.push(b'\n');
        Ok(out)
    }
}

/// Pictures of one size on a white grid, [`Sheet::GAP`] pixels apart.
struct Sheet {
    image: image::RgbImage,
    cell: (usize, usize),
    /// Where the first cell's top-left corner is: after the row titles and below the column titles.
    origin: (usize, usize),
}

impl Sheet {
    const GAP: usize = 4;
    const INK: [u8; 3] = [0; 3];

    /// A white sheet of `columns` cells of size `cell` by a row per entry of `row_titles`, the
    /// titles `(first column, columns spanned, text)` centred above their columns and `legend`
    /// below the cells.
    fn new(cell: (usize, usize), columns: usize, column_titles: &[(usize, usize, String)], row_titles: &[String], legend: &str) -> Self {
        let line = text::HEIGHT + Self::GAP;
        let left = row_titles.iter().map(|t| text::width(t) + Self::GAP).max().unwrap_or(0);
        let origin = (left + Self::GAP, line + Self::GAP);
        let mut sheet = Sheet { image: image::RgbImage::new(0, 0), cell, origin };
        // The corner of the cell past the last column and row: the sheet's width, and the top of the
        // legend's line.
        let (width, below) = sheet.corner(columns, row_titles.len());
        let height = below + line;
        sheet.image = image::RgbImage::from_pixel(width as u32, height as u32, image::Rgb([255; 3]));
        let (w, h) = cell;
        for (first, span, title) in column_titles {
            let (x, span_width) = (sheet.corner(*first, 0).0, span * (w + Self::GAP) - Self::GAP);
            text::draw(&mut sheet.image, x + span_width.saturating_sub(text::width(title)) / 2, Self::GAP, title, Self::INK);
        }
        for (row, title) in row_titles.iter().enumerate() {
            let y = sheet.corner(0, row).1 + h.saturating_sub(text::HEIGHT) / 2;
            text::draw(&mut sheet.image, Self::GAP, y, title, Self::INK);
        }
        text::draw(&mut sheet.image, origin.0, height - text::HEIGHT - Self::GAP / 2, legend, Self::INK);
        sheet
    }

    /// The top-left corner of the cell at column `col` and row `row`.
    fn corner(&self, col: usize, row: usize) -> (usize, usize) {
        let (w, h) = self.cell;
        (self.origin.0 + col * (w + Self::GAP), self.origin.1 + row * (h + Self::GAP))
    }

    /// Puts a picture of the cell's size, row-major RGB, at column `col` and row `row`.
    fn put(&mut self, col: usize, row: usize, rgb: Vec<[u8; 3]>) {
        let (w, h) = self.cell;
        let (ox, oy) = self.corner(col, row);
        for (i, p) in rgb.into_iter().enumerate().take(w * h) {
            self.image.put_pixel((ox + i % w) as u32, (oy + i / w) as u32, image::Rgb(p));
        }
    }

    /// Writes `label` in the bottom-left corner of a cell, on a box of `background`.
    fn label(&mut self, col: usize, row: usize, label: &str, colour: [u8; 3], background: [u8; 3]) {
        let (x, y) = self.corner(col, row);
        text::draw_boxed(&mut self.image, x + 1, y + self.cell.1 - text::HEIGHT - 3, label, colour, background);
    }
}

/// A sheet's row titles: its light counts.
fn row_titles(counts: &[usize]) -> Vec<String> {
    counts.iter().map(|&n| crate::report::count(n, "light")).collect()
}

/// What the lights sheet shows (crate::overlay).
const LIGHTS_LEGEND: &str = "each light's texels outlined, a cross where it points";

/// How a report reads one number from a row.
type Metric = fn(&Row) -> f64;

/// The metrics a report shows, with their titles.
const METRICS: [(&str, Metric); 3] =
    [("occlusion", |r| r.metrics.occlusion), ("unshadowed irradiance", |r| r.metrics.unshadowed), ("preview render", |r| r.render_error)];

/// Most lights `--target-error` will try.
pub const MAX_TARGET_LIGHTS: usize = 4096;

/// A rig, each of its lights' texels (crate::pipeline::extract_with_texels) and its metrics.
pub type MeasuredRig = (crate::rig::Rig, Vec<Vec<u32>>, Metrics);

/// The smallest light count whose rig has an occlusion error below `target` (a fraction), by
/// [`smallest_below`] over the rigs of a map, with its rig. `stage` is told each count tried and
/// its error. When no count is below, the error gives the last rig tried (of the most lights the
/// map makes, or of [`MAX_TARGET_LIGHTS`]) and its residual's share, which casts no shadow
/// whatever the count.
pub fn smallest_rig_below(loaded: &Loaded, base: &Params, target: f64, stage: &(dyn Fn(&str) + Sync)) -> Result<(usize, MeasuredRig)> {
    if !(target.is_finite() && target > 0.0) {
        return Err(Error::invalid("--target-error must be a positive fraction, e.g. 0.02 for 2%"));
    }
    let prepared = Prepared::new(loaded, base.lambda, &|_| {})?;
    let reference = Reference::new(&loaded.map);
    let attempt = |n: usize| -> Result<(MeasuredRig, f64, usize)> {
        stage(&format!("trying {}", crate::report::count(n, "light")));
        let (rig, texels) = prepared.extract_with_texels(&Params { budget: Budget::Lights(n), ..*base }, &|_| {})?;
        let metrics = reference.measure(&rig);
        stage(&crate::report::against_target(n, metrics.occlusion, target));
        let made = rig.lights.len();
        Ok(((rig, texels, metrics), metrics.occlusion, made))
    };
    match smallest_below(target, attempt)? {
        Found::Below(n, measured) => Ok((n, measured)),
        Found::Missed(n, (rig, ..), error) => Err(Error::invalid(crate::report::target_missed(&rig, n, error, target))),
    }
}

/// What [`smallest_below`] found.
pub enum Found<T> {
    /// The smallest count below the target, and what it made.
    Below(usize, T),
    /// No count below it: the most lights made (fewer than asked when the map gives no more, else
    /// [`MAX_TARGET_LIGHTS`]), what they made and its error.
    Missed(usize, T, f64),
}

/// The smallest count n ≤ [`MAX_TARGET_LIGHTS`] whose `attempt(n)` (what it made, its error and
/// how many lights it made) has an error below `target`, with what it made: counts double from 1
/// until one is below, then the bracket between the last miss and the first hit narrows
/// (`next_count`) until they are one apart. The error falls with the count up to noise, so the
/// count kept is below the target and one fewer is not, but a count further down may be below
/// too. An attempt that makes fewer lights than asked ends the doubling: more would make the
/// same.
pub fn smallest_below<T>(target: f64, mut attempt: impl FnMut(usize) -> Result<(T, f64, usize)>) -> Result<Found<T>> {
    // `lo`: the last count that missed the target, with its error (0: nothing below 1).
    let (mut lo, mut n) = ((0usize, f64::INFINITY), 1);
    let (mut hi, mut best, mut hi_error) = loop {
        let (made, error, lights) = attempt(n)?;
        if error < target {
            break (n, made, error);
        }
        if lights < n || 2 * n > MAX_TARGET_LIGHTS {
            return Ok(Found::Missed(lights, made, error));
        }
        lo = (n, error);
        n *= 2;
    };
    let mut bisect = false;
    while hi - lo.0 > 1 {
        let width = hi - lo.0;
        let n = if bisect { (lo.0 + hi) / 2 } else { next_count(lo, (hi, hi_error), target) };
        let (made, error, _) = attempt(n)?;
        if error < target {
            (hi, best, hi_error) = (n, made, error);
        } else {
            lo = (n, error);
        }
        // A guess that narrowed the bracket by less than half hands the next step to bisection,
        // so that the search never takes more than twice bisection's steps.
        bisect = !bisect && 2 * (hi - lo.0) > width;
    }
    Ok(Found::Below(hi, best))
}

/// The count to try strictly between `lo` (missed the target, with its error) and `hi` (below
/// it): where the power law through both errors, error ∝ N^−p as the shared maps' are (p ≈
/// 0.8 between 16 and 256 lights), meets the target, rounded up; the midpoint where the errors
/// do not fall.
fn next_count((lo, lo_error): (usize, f64), (hi, hi_error): (usize, f64), target: f64) -> usize {
    let (inside_low, inside_high) = (lo + 1, hi - 1);
    if lo == 0 || !(lo_error > hi_error && hi_error > 0.0) {
        return (lo + hi) / 2;
    }
    let p = (lo_error / hi_error).ln() / (hi as f64 / lo as f64).ln();
    let crossing = lo as f64 * (lo_error / target).powf(1.0 / p);
    (crossing.ceil() as usize).clamp(inside_low, inside_high)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The counts [`smallest_below`] tries on the error curve `error` of a map that makes at most
    /// `most` lights, and the count it keeps (`Err`: the count it ended on, none below).
    fn search(target: f64, most: usize, error: impl Fn(usize) -> f64) -> (Vec<usize>, std::result::Result<usize, usize>) {
        let mut tried = Vec::new();
        let found = smallest_below(target, |n| {
            tried.push(n);
            let made = n.min(most);
            Ok(((), error(made), made))
        })
        .unwrap();
        (
            tried,
            match found {
                Found::Below(n, ()) => Ok(n),
                Found::Missed(n, (), _) => Err(n),
            },
        )
    }

    #[test]
    fn on_a_power_law_the_search_lands_on_the_crossing_at_once() {
        // 40% at one light, falling as N^-0.8: 2% is crossed at N = 20^(1/0.8) = 42.3.
        let (tried, kept) = search(0.02, usize::MAX, |n| 0.4 * (n as f64).powf(-0.8));
        assert_eq!(kept, Ok(43));
        // Doubling to 64, then 43 and 42: three fewer rigs than bisection's 48, 40, 44, 42, 43.
        assert_eq!(tried, [1, 2, 4, 8, 16, 32, 64, 43, 42]);
    }

    #[test]
    fn the_count_kept_is_below_and_one_fewer_is_not_on_noisy_curves() {
        for seed in 0..200u64 {
            // A power law with ±8% of noise that differs from count to count, as a descent's does.
            let noise = |n: usize| {
                let h = (n as u64 ^ seed.wrapping_mul(0x9e37_79b9_7f4a_7c15)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
                1.0 + 0.16 * ((h >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
            };
            let error = |n: usize| 0.4 * (n as f64).powf(-0.8) * noise(n);
            let target = 0.002 + 0.0001 * seed as f64;
            let (tried, kept) = search(target, usize::MAX, error);
            let n = kept.unwrap();
            assert!(error(n) < target && (n == 1 || error(n - 1) >= target), "seed {seed}: kept {n}");
            // Never more than twice the bisection's steps after the doubling.
            let doubling = tried.iter().take_while(|&&t| t.is_power_of_two() && error(t) >= target).count() + 1;
            let bracket = tried[doubling - 1] / 2;
            assert!(tried.len() - doubling <= 2 * bracket.max(1).ilog2() as usize + 1, "seed {seed}: {tried:?}");
        }
    }

    #[test]
    fn a_curve_that_never_gets_below_the_target_gives_nothing() {
        let (tried, kept) = search(0.01, usize::MAX, |_| 0.02);
        assert_eq!(kept, Err(MAX_TARGET_LIGHTS));
        assert_eq!(tried.last(), Some(&MAX_TARGET_LIGHTS));
    }

    #[test]
    fn a_map_that_makes_no_more_lights_ends_the_doubling() {
        // 13 lights at most: the doubling stops at the first count that makes fewer than asked.
        let error = |n: usize| 0.4 * (n as f64).powf(-0.8);
        let (tried, kept) = search(0.01, 13, error);
        assert_eq!((tried, kept), (vec![1, 2, 4, 8, 16], Err(13)));
        // Where the 13 are below the target and 12 are not, 13 is kept.
        let target = (error(12) + error(13)) / 2.0;
        let (tried, kept) = search(target, 13, error);
        assert_eq!(kept, Ok(13));
        assert!(tried.iter().all(|&n| n <= 16), "{tried:?}");
    }
}
