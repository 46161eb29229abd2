//! Human-readable summaries for the terminal: what `extract` made and what `info` found.

use crate::components;
use crate::input::{Clamped, Loaded};
use crate::lights::Light;
use crate::methods::Method;
use crate::metrics::Metrics;
use crate::rig::{Parameters, Rig, RigLight};
use crate::threshold::Threshold;
use crate::units::luminance;
use std::fmt::Write;

/// Azimuth and elevation in degrees of a rig-frame direction (azimuth 0 = +X, 90 = +Y), as the
/// tables print them (to two places).
fn az_el(d: [f64; 3]) -> (f64, f64) {
    (zero_if_rounded_away(d[1].atan2(d[0]).to_degrees(), 2), zero_if_rounded_away(d[2].clamp(-1.0, 1.0).asin().to_degrees(), 2))
}

/// `x`, or 0 if printed to `places` it rounds to nothing, so that it prints as 0 rather than −0
/// (τ = μ − σ where the two agree but for rounding; a light on the horizon at −1e-15°).
fn zero_if_rounded_away(x: f64, places: i32) -> f64 {
    if x.abs() < 0.5 * 10f64.powi(-places) {
        0.0
    } else {
        x
    }
}

fn percent(part: f64, whole: f64) -> f64 {
    if whole > 0.0 {
        100.0 * part / whole
    } else {
        0.0
    }
}

/// What a file that leaves the residual out (by `option`) lacks, for the terminal; `None` when
/// the residual holds no light.
pub fn left_out(rig: &Rig, file: &std::path::Path, option: &str) -> Option<String> {
    let (residual, map) = (luminance(rig.energy.residual), luminance(rig.energy.map));
    (!rig.residual.is_empty())
        .then(|| format!("note: {} leaves out the residual, {:.2}% of the map's light ({option})", file.display(), percent(residual, map)))
}

/// One map converted in batch mode: its rig, the notes to say after the table and, measured,
/// its metrics and preview render error.
pub struct BatchMap {
    /// The rig.
    pub rig: Rig,
    /// What to say of its outputs.
    pub notes: Vec<String>,
    /// With `--measure`: its errors against its map.
    pub errors: Option<(Metrics, f64)>,
}

/// A radiance, luminance statistic or energy as the summaries print it: to four decimals, or
/// from a million on in scientific notation with four decimals (a map with a corrupt texel of
/// 3e38 printed a τ of 37 digits).
fn value(x: f64) -> String {
    if x.abs() < 1e6 {
        format!("{:.4}", zero_if_rounded_away(x, 4))
    } else {
        format!("{x:.4e}")
    }
}

/// A number the user gave (λ, ε, a rig's direction's length) as they would write it: the
/// shortest that reads back, with an exponent outside 1e-4..1e6, where `Display` has none (λ =
/// 1e-30 printed 30 zeros).
pub fn given(x: f64) -> String {
    if x == 0.0 || (1e-4..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// "1 light", "2 lights": `n` and `noun`, plural but for one.
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// How a rig of `n` lights tried by `extract --target-error` fares: its occlusion error against
/// the target (both fractions).
pub fn against_target(n: usize, occlusion: f64, target: f64) -> String {
    let side = if occlusion < target { "below" } else { "not below" };
    format!("{}: occlusion error {:.3}%, {side} the target {}", count(n, "light"), 100.0 * occlusion, target_percent(target))
}

/// `--target-error` as a percentage, to three places, or with an exponent where those would
/// show nothing (1e-9 was "the target 0.000%").
fn target_percent(target: f64) -> String {
    let percent = 100.0 * target;
    if percent >= 1e-3 {
        format!("{percent:.3}%")
    } else {
        format!("{percent:.1e}%")
    }
}

/// What `extract --target-error` found: the count it chose, `occlusion` its error, and that one
/// light fewer misses the target (the search's invariant).
pub fn search_result(n: usize, occlusion: f64, target: f64) -> String {
    let fewer = match n - 1 {
        0 => String::new(),
        1 => " (1 light misses it)".into(),
        fewer => format!(" ({fewer} lights miss it)"),
    };
    format!("{}{fewer}", against_target(n, occlusion, target))
}

/// Why `extract --target-error` found no count below `target`: `rig`, the last it tried, of `n`
/// lights (fewer than [`MAX_TARGET_LIGHTS`](crate::compare::MAX_TARGET_LIGHTS) when the map makes
/// no more), has an occlusion error of `occlusion`, and the residual's share of the light casts
/// no shadow however many lights there are.
pub fn target_missed(rig: &Rig, n: usize, occlusion: f64, target: f64) -> String {
    let (tried, why) = if n < crate::compare::MAX_TARGET_LIGHTS {
        (String::new(), ", and too few texels above τ give light to cut into more")
    } else {
        (format!(" of up to {}", count(n, "light")), "")
    };
    let mut s = format!(
        "no rig{tried} has an occlusion error below the target {}: with {} it is {:.3}%{why}",
        target_percent(target),
        count(n, "light"),
        100.0 * occlusion
    );
    let residual = percent(luminance(rig.energy.residual), luminance(rig.energy.map));
    if residual >= 0.005 {
        let _ = write!(
            s,
            "; the residual, {residual:.2}% of the map's light, casts no shadow (a lower λ, --lambda, puts more of the map in lights)"
        );
    }
    s
}

/// The summary `extract` prints: the map's size and threshold (of a rig that names its map and
/// how it was made, as extract's do), the lights, the energy split and what was clamped.
pub fn summary(rig: &Rig, verbose: bool) -> String {
    let mut s = String::new();
    let p = rig.parameters.as_ref();
    if let (Some(src), Some(p)) = (&rig.source, p) {
        let t = &p.threshold;
        // The published methods take the whole map: their rigs record a τ they did not use.
        let how = if p.made_by(Method::Sis) {
            format!(
                "τ = {} (μ {} + λ {} × σ {}), {}",
                value(t.tau),
                value(t.mean),
                given(t.lambda),
                value(t.sigma),
                count(p.components, "bright component")
            )
        } else {
            format!("{} over the whole map", p.method)
        };
        let _ = writeln!(
            s,
            "{}: {}x{} {}{}, {}; {how}",
            src.path,
            src.width,
            src.height,
            src.format.name(),
            src.layer.as_ref().map(|l| format!(" layer {l}")).unwrap_or_default(),
            src.projection.name(),
        );
        if let Some(primaries) = &src.primaries {
            let _ = writeln!(s, "  converted from {primaries} primaries to linear Rec. 709");
        }
    }
    let _ = writeln!(
        s,
        "{}{}, residual: SH order {}",
        count(rig.lights.len(), "light"),
        p.map(budget).unwrap_or_default(),
        rig.residual.sh_order
    );
    if let Some(n) = p.and_then(|p| p.lights_requested) {
        if rig.lights.is_empty() {
            let _ = writeln!(s, "  no texel is above τ: the whole map is the residual");
        } else if rig.lights.len() < n {
            let _ = writeln!(s, "  fewer lights than requested: too few texels above τ give light to cut into more");
        }
    }
    if let Some(p) = p.filter(|p| p.components_in_residual > 0) {
        let _ = writeln!(s, "  {} of {} bright components got no light and stay in the residual", p.components_in_residual, p.components);
    }
    let e = &rig.energy;
    let (map_y, lights_y, residual_y) = (luminance(e.map), luminance(e.lights), luminance(e.residual));
    let disagreement =
        (0..3).map(|c| ((e.lights[c] + e.residual[c] - e.map[c]) / e.map[c].max(f64::MIN_POSITIVE)).abs()).fold(0.0, f64::max);
    // Importance sampling conserves luminance alone (crate::methods::importance).
    let agreement = if p.is_some_and(|p| p.made_by(Method::Importance)) {
        format!("luminance exact; colours are Monte Carlo estimates, within {disagreement:.1e}")
    } else {
        format!("sums agree to {disagreement:.1e}")
    };
    let _ = writeln!(
        s,
        "energy R {} G {} B {} = lights {:.2}% + residual {:.2}% ({agreement})",
        value(e.map[0]),
        value(e.map[1]),
        value(e.map[2]),
        percent(lights_y, map_y),
        percent(residual_y, map_y),
    );
    if let Some(c) = rig.clamped.filter(|c| c.pixels > 0) {
        let _ = writeln!(s, "clamped {}", clamped(&c));
    }
    if verbose {
        light_table(&mut s, &rig.lights, map_y);
    }
    s
}

/// The table of `lights` that `-v` and `info` print: where each points, its size and its share
/// of the map's light (luminance `map_y`).
fn light_table<'a>(s: &mut String, lights: impl IntoIterator<Item = &'a RigLight>, map_y: f64) {
    let _ = writeln!(s, "  id          azimuth  elev.   Ω (sr)     diameter  share");
    for l in lights {
        let (az, el) = az_el(l.direction);
        let _ = writeln!(
            s,
            "  {:<10} {:>7.2}° {:>6.2}°  {:<10.3e} {:>7.3}°  {:>5.2}%",
            l.id,
            az,
            el,
            l.solid_angle,
            l.angular_diameter.to_degrees(),
            percent(luminance(l.irradiance), map_y)
        );
    }
}

/// The light budget `extract` was given, " (64 requested)" or " (ε = 0.01 sr)"; nothing for a
/// rig that records neither.
fn budget(p: &Parameters) -> String {
    match (p.lights_requested, p.epsilon) {
        (Some(n), _) => format!(" ({n} requested)"),
        (_, Some(e)) => format!(" (ε = {} sr)", given(e)),
        _ => String::new(),
    }
}

/// What `export -v` prints: every light of `rig`, as `extract -v` does.
pub fn lights(rig: &Rig) -> String {
    let mut s = String::new();
    light_table(&mut s, &rig.lights, luminance(rig.energy.map));
    s
}

/// What was clamped on load, for the summary and `info`: "3 pixels to zero (1 non-finite), 0.0012%
/// of the energy", and what became of +∞ samples, which are not set to zero (`input::sanitize`).
fn clamped(c: &Clamped) -> String {
    let overflowed = match c.infinite {
        0 => String::new(),
        n => format!(
            "; +inf channels ({}: past what the file holds) read as their channel's brightest finite value on the map, \
             the least they held, the others set to zero",
            count(n as usize, "pixel")
        ),
    };
    format!(
        "{}{} ({} non-finite), {:.4}% of the energy{overflowed}",
        count(c.pixels as usize, "pixel"),
        if c.infinite == 0 { " to zero" } else { "" },
        c.non_finite,
        100.0 * c.energy_fraction,
    )
}

/// What `info` prints of a rig file: the map it was made from and how, the share of the map's
/// light its lights hold now (an edit may have dimmed or deleted some since `energy.lights`
/// was written) and its `spots` brightest lights.
pub fn rig_info(rig: &Rig, file: &std::path::Path, spots: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "file        {}", crate::stdio::input_name(file).display());
    let by = rig.generator.as_ref().map_or_else(|| "no generator named".to_owned(), |g| format!("by {g}"));
    let _ = writeln!(s, "rig         {}, {by}", rig.schema);
    match &rig.source {
        Some(src) => {
            let layer = src.layer.as_ref().map(|l| format!(", layer {l}")).unwrap_or_default();
            let _ = writeln!(
                s,
                "map         {} ({} {}x{}, {}{layer})",
                src.path,
                src.format.name(),
                src.width,
                src.height,
                src.projection.name()
            );
            if let Some(primaries) = &src.primaries {
                let _ = writeln!(s, "primaries   {primaries}, converted to linear Rec. 709");
            }
            let _ = writeln!(s, "sha256      {}", src.sha256);
        }
        None => {
            let _ = writeln!(s, "map         none named (a rig written by hand): \"the map\" below is its lights and residual");
        }
    }
    let p = rig.parameters.as_ref();
    let method = match p {
        Some(p) if p.made_by(Method::Sis) => format!("{}, λ {}", p.method, given(p.lambda)),
        Some(p) => p.method.clone(),
        None => "none named".into(),
    };
    let _ = writeln!(s, "method      {method}; residual SH order {}", rig.residual.sh_order);
    let e = &rig.energy;
    let _ = writeln!(s, "energy      R {}  G {}  B {}  (the map's, Σ L·Ω)", value(e.map[0]), value(e.map[1]), value(e.map[2]));
    if let Some(c) = &rig.clamped {
        let _ = writeln!(s, "clamped     {}", clamped(c));
    }
    let map_y = luminance(e.map);
    let _ = writeln!(s, "residual    {:.2}% of the map's light", percent(luminance(rig.residual.energy), map_y));
    let held = luminance(rig.light_energy());
    let made = luminance(e.lights);
    let since = if (held - made).abs() > 1e-9 * made { format!(" ({:.2}% when it was made)", percent(made, map_y)) } else { String::new() };
    let mut brightest: Vec<&RigLight> = rig.lights.iter().collect();
    brightest.sort_by(|a, b| luminance(b.irradiance).total_cmp(&luminance(a.irradiance)));
    let shown = if spots > 0 && !brightest.is_empty() { "; the brightest:" } else { "" };
    let edited = rig.edited_lights();
    if !edited.is_empty() {
        let _ = writeln!(s, "edited      {}", edited_lights(&edited));
    }
    let _ = writeln!(
        s,
        "lights      {}{} holding {:.2}% of the map's light{since}{shown}",
        rig.lights.len(),
        p.map(budget).unwrap_or_default(),
        percent(held, map_y)
    );
    if !shown.is_empty() {
        light_table(&mut s, brightest.into_iter().take(spots), map_y);
    }
    s
}

/// What `info RIG --map MAP` adds: where the rig was measured (whether `map` is the very file
/// the rig was made from, `same_file` by SHA-256; `None` for a rig that names no map), then its
/// [`errors`].
pub fn measured(map: &std::path::Path, same_file: Option<bool>, metrics: &Metrics, render_error: f64) -> String {
    let which = match same_file {
        Some(true) => "the file the rig was made from",
        Some(false) => "not the file the rig was made from: its SHA-256 differs",
        None => "the rig names no map to check it against",
    };
    format!("against     {} ({which})\n{}", crate::stdio::input_name(map).display(), errors(metrics, render_error))
}

/// A rig's errors against its map as `compare` measures them (`render_error` its preview's),
/// and the energy it keeps.
pub fn errors(metrics: &Metrics, render_error: f64) -> String {
    let e = metrics.energy_ratio.map(|r| 100.0 * r);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "errors      unshadowed {:.3}%  occlusion {:.3}%  preview render {:.2}%  (as compare measures them)",
        100.0 * metrics.unshadowed,
        100.0 * metrics.occlusion,
        100.0 * render_error
    );
    let kept = |r: f64| if r.is_finite() { format!("{r:.2}%") } else { "∞ (the map has none)".into() };
    let _ = writeln!(s, "kept        R {}  G {}  B {} of the map's energy (lights + residual)", kept(e[0]), kept(e[1]), kept(e[2]));
    s
}

/// What `info` prints: the file, its energy, clamping, and the `spots` brightest components
/// above τ = μ + `lambda`·σ.
pub fn info(loaded: &Loaded, lambda: f64, spots: usize) -> crate::Result<String> {
    let mut s = String::new();
    let src = &loaded.source;
    let map = &loaded.map;
    let energy = map.energy();
    let _ = writeln!(s, "file        {}", crate::stdio::input_name(std::path::Path::new(&src.path)).display());
    let _ = writeln!(s, "format      {} ({}x{}, {})", src.format.name(), src.width, src.height, src.projection.name());
    if loaded.layers.len() > 1 {
        let read = src.layer.as_deref().unwrap_or(crate::input::OWN_LAYER);
        let marked: Vec<String> = loaded.layers.iter().map(|l| if l == read { format!("{l} (read)") } else { l.clone() }).collect();
        let _ = writeln!(s, "layers      {}", marked.join(", "));
    } else if let Some(layer) = &src.layer {
        let _ = writeln!(s, "layer       {layer}");
    }
    for reading in &loaded.readings {
        let _ = writeln!(s, "{:<12}{reading}", reading.label());
    }
    if let Some(primaries) = &src.primaries {
        let _ = writeln!(s, "primaries   {primaries}, converted to linear Rec. 709");
    }
    if src.projection != crate::input::Projection::Latlong {
        let _ = writeln!(s, "resampled   {}x{} lat-long, energy conserved", map.grid.width, map.grid.height);
    }
    let _ = writeln!(s, "sha256      {}", src.sha256);
    let _ = writeln!(s, "energy      R {}  G {}  B {}  (Σ L·Ω)", value(energy[0]), value(energy[1]), value(energy[2]));
    let _ = writeln!(s, "clamped     {}", clamped(&loaded.clamped));
    let threshold = Threshold::measure(map, lambda)?;
    let _ = writeln!(s, "luminance   μ {}  σ {}", value(threshold.mean), value(threshold.sigma));
    let mut found: Vec<Light> =
        components::find(map, &threshold).into_iter().enumerate().map(|(i, c)| Light::from_texels(map, c.texels, i)).collect();
    found.sort_by(Light::brightest_first);
    let shown = if spots > 0 && !found.is_empty() { "; the brightest:" } else { "" };
    let _ = writeln!(s, "bright spots {} above τ(λ = {}) {}{shown}", found.len(), given(threshold.lambda), value(threshold.tau));
    for spot in found.iter().take(spots) {
        let (az, el) = az_el(spot.direction.to_array());
        let (u, v) = crate::sphere::uv_from_dir(spot.direction);
        let _ = writeln!(
            s,
            "  azimuth {:>7.2}°  elevation {:>6.2}°  pixel ({:>5}, {:>5})  Ω {:.3e} sr  {:>5.2}% of the energy",
            az,
            el,
            (u * map.grid.width as f64) as usize,
            (v * map.grid.height as f64) as usize,
            spot.solid_angle,
            percent(spot.power(), luminance(energy))
        );
    }
    Ok(s)
}

/// What `export` says of lights an edit left with a radiance that is not irradiance / solid_angle
/// ([`Rig::edited_lights`]).
pub fn edited_lights(ids: &[&str]) -> String {
    let (first, more) = (ids.iter().take(4).copied().collect::<Vec<_>>().join(", "), ids.len().saturating_sub(4));
    let more = if more > 0 { format!(" and {more} more") } else { String::new() };
    format!(
        "{first}{more}: radiance is not irradiance / solid_angle, as if edited; the writers read a light's direction, \
         irradiance and angular_diameter alone (edit irradiance to tint or dim it, angular_diameter to size it)"
    )
}

/// The table `extract --out-dir` prints at the end: one row per map, from each map's rig (and
/// its notes, not shown here).
pub fn batch_table(outcomes: &[crate::batch::Outcome<BatchMap>]) -> String {
    let mut s = String::new();
    let width = outcomes.iter().map(|o| o.map.display().to_string().chars().count()).max().unwrap_or(3).max(3);
    // Measured maps (`extract --measure`) get their errors as three more columns.
    let measured = outcomes.iter().any(|o| o.result.as_ref().is_ok_and(|c| c.errors.is_some()));
    let columns = |a: &str, b: &str, c: &str| if measured { format!(" {a:>8} {b:>8} {c:>8}") } else { String::new() };
    let (heads, blank) = (columns("unshad.%", "occl.%", "render%"), columns("-", "-", "-"));
    let _ = writeln!(s, "{:<width$} {:>7} {:>8} {:>9}{heads} {:>8}  status", "map", "lights", "lights%", "residual%", "seconds");
    for o in outcomes {
        let name = o.map.display().to_string();
        match &o.result {
            Ok(BatchMap { rig, errors, .. }) => {
                let e = &rig.energy;
                let errors = match errors {
                    Some((m, render)) => format!(" {:>7.3}% {:>7.3}% {:>7.2}%", 100.0 * m.unshadowed, 100.0 * m.occlusion, 100.0 * render),
                    None => blank.clone(),
                };
                let _ = writeln!(
                    s,
                    "{:<width$} {:>7} {:>7.2}% {:>8.2}%{errors} {:>8.2}  ok",
                    name,
                    rig.lights.len(),
                    percent(luminance(e.lights), luminance(e.map)),
                    percent(luminance(e.residual), luminance(e.map)),
                    o.seconds
                );
            }
            Err(_) => {
                let _ = writeln!(s, "{:<width$} {:>7} {:>8} {:>9}{blank} {:>8.2}  FAILED", name, "-", "-", "-", o.seconds);
            }
        }
    }
    let failed = outcomes.iter().filter(|o| o.result.is_err()).count();
    let _ = writeln!(s, "{}, {} converted, {} failed", count(outcomes.len(), "map"), outcomes.len() - failed, failed);
    s
}
