//! Every reader on real and generated files: formats, compressions, sample types, channel
//! layouts, probes, and the errors broken files must give.

mod common;

use common::*;
use glam::DVec3;
use lightrig::input::{cube::CubeMap, load_bytes, pfm, probe::Probe, resample::Projected, Limits, LoadOptions, Projection, Reading};
use lightrig::pipeline::{extract, Budget, Params};

fn test_pixels(width: usize, height: usize) -> Vec<[f32; 3]> {
    (0..width * height).map(|i| [(i % 17) as f32 * 0.25, (i % 5) as f32 + 0.5, ((i * 7) % 11) as f32 * 0.125]).collect()
}

fn write_exr(width: usize, height: usize, compression: exr::prelude::Compression, half: bool) -> Vec<u8> {
    use exr::prelude::*;
    let pixels = test_pixels(width, height);
    let mut bytes = std::io::Cursor::new(Vec::new());
    if half {
        let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
            let [r, g, b] = pixels[p.y() * width + p.x()];
            (f16::from_f32(r), f16::from_f32(g), f16::from_f32(b))
        });
        let layer = Layer::new((width, height), LayerAttributes::default(), Encoding { compression, ..Encoding::default() }, channels);
        Image::from_layer(layer).write().to_buffered(&mut bytes).unwrap();
    } else {
        let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
            let [r, g, b] = pixels[p.y() * width + p.x()];
            (r, g, b)
        });
        let layer = Layer::new((width, height), LayerAttributes::default(), Encoding { compression, ..Encoding::default() }, channels);
        Image::from_layer(layer).write().to_buffered(&mut bytes).unwrap();
    }
    bytes.into_inner()
}

#[test]
fn exr_of_every_lossless_compression_and_both_sample_types_reads_back() {
    use exr::prelude::Compression::*;
    let (w, h) = (64, 32);
    let want = test_pixels(w, h);
    for compression in [Uncompressed, RLE, ZIP1, ZIP16, PIZ] {
        for half in [false, true] {
            let bytes = write_exr(w, h, compression, half);
            let loaded =
                load_bytes(&bytes, "t.exr", &LoadOptions::default()).unwrap_or_else(|e| panic!("{compression:?} half={half}: {e}"));
            assert_eq!(loaded.map.pixels, want, "{compression:?} half={half}");
        }
    }
}

#[test]
fn a_luminance_only_exr_reads_as_grey() {
    use exr::prelude::*;
    let (w, h) = (32, 16);
    let channels = SpecificChannels::build().with_channel("Y").with_pixel_fn(|p: Vec2<usize>| ((p.x() + p.y()) as f32,));
    let layer = Layer::new((w, h), LayerAttributes::default(), Encoding::FAST_LOSSLESS, channels);
    let mut bytes = std::io::Cursor::new(Vec::new());
    Image::from_layer(layer).write().to_buffered(&mut bytes).unwrap();
    let loaded = load_bytes(&bytes.into_inner(), "y.exr", &LoadOptions::default()).unwrap();
    assert_eq!(loaded.map.pixels[w + 3], [4.0, 4.0, 4.0]);
}

/// OpenEXR's luminance-chroma form (Y, RY, BY) is refused by name rather than read as its grey
/// Y: the colour would be lost without a word.
#[test]
fn a_luminance_chroma_exr_is_refused_rather_than_read_as_grey() {
    let chroma = |prefix: &str| [(format!("{prefix}Y"), 1.0), (format!("{prefix}RY"), 0.5), (format!("{prefix}BY"), -0.3)].to_vec();
    for (channels, which) in [(chroma(""), "OpenEXR file holds"), (chroma("sky."), "OpenEXR layer sky holds")] {
        let err = load_bytes(&exr_of_channels(&channels), "yc.exr", &LoadOptions::default()).unwrap_err();
        assert!(matches!(err, lightrig::Error::Unsupported(_)));
        assert!(err.to_string().contains(&format!("{which} luminance and chroma (Y, RY, BY)")), "{err}");
    }
    // Y alone is luminance, read as grey; R, G, B beside the chroma win.
    let rgb_too = [chroma(""), layer("", "RGB", &[1.0, 2.0, 3.0])].concat();
    assert_eq!(load_bytes(&exr_of_channels(&rgb_too), "rgb.exr", &LoadOptions::default()).unwrap().map.pixels[0], [1.0, 2.0, 3.0]);
}

/// OpenEXR 3's newer compressions (HTJ2K, ZSTD) are refused by name, with what to save the map
/// with instead: the exr crate calls some "unimplemented" and others a broken file.
#[test]
fn an_exr_in_a_compression_lightrig_cannot_decode_is_refused_by_name() {
    let bytes = exr_of_channels(&layer("", "RGB", &[1.0, 2.0, 3.0]));
    let attribute = b"compression\0compression\0\x01\0\0\0";
    let at = bytes.windows(attribute.len()).position(|w| w == attribute).unwrap() + attribute.len();
    let compressed_with = |code: u8| {
        let mut bytes = bytes.clone();
        bytes[at] = code;
        load_bytes(&bytes, "new.exr", &LoadOptions::default())
    };
    for (code, named) in
        [(10, "HTJ2K256 compression"), (11, "HTJ2K32 compression"), (13, "ZSTD compression"), (200, "compression method 200")]
    {
        let err = compressed_with(code).unwrap_err();
        let said = format!("unsupported: OpenEXR file uses {named}, which lightrig's OpenEXR reader does not decode: save the map with ZIP, PIZ or DWAA compression");
        assert_eq!(err.to_string(), said);
    }
    assert_eq!(compressed_with(bytes[at]).unwrap().map.pixels[0], [1.0, 2.0, 3.0]);
}

#[test]
fn an_exr_without_colour_channels_is_refused_by_name() {
    use exr::prelude::*;
    let refusal = |channels: AnyChannels<FlatSamples>| {
        let layer = Layer::new((8, 4), LayerAttributes::default(), Encoding::FAST_LOSSLESS, channels);
        let mut bytes = std::io::Cursor::new(Vec::new());
        Image::from_layer(layer).write().to_buffered(&mut bytes).unwrap();
        let err = load_bytes(&bytes.into_inner(), "x.exr", &LoadOptions::default()).unwrap_err();
        assert!(matches!(err, lightrig::Error::Unsupported(_)));
        err.to_string()
    };
    let channel = |name: &str| AnyChannel::new(name, FlatSamples::F32(vec![1.0; 32]));
    let said = "OpenEXR file has no colour that lightrig reads (R, G and B together, or Y for luminance); its channels:";
    assert_eq!(refusal(AnyChannels::sort(vec![channel("Z")].into())), format!("unsupported: {said} Z"));
    // R and G alone are part of a colour, not one: the refusal says all three are needed.
    assert_eq!(refusal(AnyChannels::sort(vec![channel("R"), channel("G")].into())), format!("unsupported: {said} G, R"));
}

/// Blender 5.0 reads a file's r, g, b as its R, G, B (measured), and so does lightrig, the
/// exact spelling first; a lower-case y is a vector's, not luminance.
#[test]
fn an_exr_of_lower_case_colour_channels_reads_as_r_g_b() {
    let read = |channels: &[(&str, f32)]| {
        let channels: Vec<(String, f32)> = channels.iter().map(|&(name, value)| (name.to_string(), value)).collect();
        load_bytes(&exr_of_channels(&channels), "x.exr", &LoadOptions::default()).map(|loaded| loaded.map.pixels[0])
    };
    assert_eq!(read(&[("r", 1.0), ("g", 2.0), ("b", 3.0)]).unwrap(), [1.0, 2.0, 3.0]);
    assert_eq!(read(&[("R", 1.0), ("g", 2.0), ("B", 3.0)]).unwrap(), [1.0, 2.0, 3.0]);
    assert_eq!(read(&[("R", 1.0), ("r", 5.0), ("G", 2.0), ("B", 3.0)]).unwrap(), [1.0, 2.0, 3.0]);
    assert_eq!(read(&[("diffuse.r", 1.0), ("diffuse.g", 2.0), ("diffuse.b", 3.0)]).unwrap(), [1.0, 2.0, 3.0]);
    let err = read(&[("x", 1.0), ("y", 2.0), ("z", 3.0)]).unwrap_err().to_string();
    assert!(err.contains("no colour that lightrig reads"), "{err}");
}

#[test]
fn a_multilayer_exr_is_read_from_its_combined_or_only_colour_layer() {
    let read = |channels: Vec<Vec<(String, f32)>>| load_bytes(&exr_of_channels(&channels.concat()), "m.exr", &LoadOptions::default());
    // Blender's multilayer render: its image is the Combined pass, among others with colour.
    let blender = read(vec![
        layer("ViewLayer.Combined.", "RGBA", &[1.0, 2.0, 3.0, 1.0]),
        layer("ViewLayer.DiffCol.", "RGB", &[9.0; 3]),
        layer("ViewLayer.Depth.", "Z", &[5.0]),
    ]);
    assert!(blender.unwrap().map.pixels.iter().all(|&p| p == [1.0, 2.0, 3.0]));
    let only = read(vec![layer("beauty.", "RGB", &[4.0, 5.0, 6.0]), layer("depth.", "Z", &[1.0])]);
    assert_eq!(only.unwrap().map.pixels[0], [4.0, 5.0, 6.0]);
    let grey = read(vec![layer("lum.", "Y", &[7.0]), layer("mask.", "A", &[1.0])]);
    assert_eq!(grey.unwrap().map.pixels[0], [7.0; 3]);
    // The file's own channels come before any layer's.
    let own = read(vec![layer("", "RGB", &[1.0; 3]), layer("other.", "RGB", &[2.0; 3])]);
    assert_eq!(own.unwrap().map.pixels[0], [1.0; 3]);
    // Of two colour layers, neither Combined, none is guessed at.
    let err = read(vec![layer("beauty.", "RGB", &[1.0; 3]), layer("diffuse.", "RGB", &[2.0; 3])]).unwrap_err();
    assert!(matches!(err, lightrig::Error::Unsupported(_)));
    assert!(err.to_string().contains("several colour layers") && err.to_string().contains("beauty, diffuse"), "{err}");
}

/// A multi-part OpenEXR file: each part named, sized and filled with one R, G, B value.
fn exr_of_parts(parts: &[(&str, (usize, usize), [f32; 3])]) -> Vec<u8> {
    use exr::prelude::*;
    let layers: Vec<Layer<AnyChannels<FlatSamples>>> = parts
        .iter()
        .map(|&(name, (w, h), rgb)| {
            let list = ["R", "G", "B"].into_iter().zip(rgb).map(|(c, v)| AnyChannel::new(c, FlatSamples::F32(vec![v; w * h]))).collect();
            Layer::new((w, h), LayerAttributes::named(name), Encoding::FAST_LOSSLESS, AnyChannels::sort(list))
        })
        .collect();
    let mut bytes = std::io::Cursor::new(Vec::new());
    Image::from_layers(ImageAttributes::with_size((16, 8)), layers).write().to_buffered(&mut bytes).unwrap();
    bytes.into_inner()
}

#[test]
fn layer_reads_the_layer_it_names_in_full_or_by_its_last_part() {
    let blender = exr_of_channels(
        &[layer("ViewLayer.Combined.", "RGBA", &[1.0, 2.0, 3.0, 1.0]), layer("ViewLayer.DiffCol.", "RGB", &[9.0, 8.0, 7.0])].concat(),
    );
    let read = |bytes: &[u8], layer: Option<&str>| {
        load_bytes(bytes, "m.exr", &LoadOptions { layer: layer.map(str::to_owned), ..LoadOptions::default() })
    };
    for name in ["ViewLayer.DiffCol", "DiffCol"] {
        let diffuse = read(&blender, Some(name)).unwrap();
        assert_eq!((diffuse.map.pixels[0], diffuse.source.layer.as_deref()), ([9.0, 8.0, 7.0], Some("ViewLayer.DiffCol")), "{name}");
    }
    assert_eq!(read(&blender, None).unwrap().source.layer.as_deref(), Some("ViewLayer.Combined"), "the rig says which layer");
    let err = read(&blender, Some("Diff")).unwrap_err().to_string();
    assert!(err.contains(r#"no colour layer "Diff"; its layers: ViewLayer.Combined, ViewLayer.DiffCol"#), "{err}");
    let views = exr_of_channels(&[layer("left.Combined.", "RGB", &[1.0; 3]), layer("right.Combined.", "RGB", &[2.0; 3])].concat());
    let err = read(&views, Some("Combined")).unwrap_err().to_string();
    assert!(err.ends_with(r#"--layer "Combined" ends several layers' names: left.Combined, right.Combined; give one in full"#), "{err}");
    assert_eq!(read(&views, Some("right.Combined")).unwrap().map.pixels[0], [2.0; 3]);
    // Of two colour layers, neither Combined, the error says how to choose.
    let two = exr_of_channels(&[layer("beauty.", "RGB", &[1.0; 3]), layer("diffuse.", "RGB", &[2.0; 3])].concat());
    assert!(read(&two, None).unwrap_err().to_string().ends_with("beauty, diffuse; choose one with --layer NAME"));
    assert_eq!(read(&two, Some("diffuse")).unwrap().map.pixels[0], [2.0; 3]);
    // A plain file's own channels have no name; a layer asked of it is not there.
    let plain = exr_of_channels(&layer("", "RGB", &[5.0; 3]));
    assert_eq!(
        (read(&plain, None).unwrap().source.layer, read(&plain, None).unwrap().layers),
        (None, vec!["(the file's own R, G, B)".to_string()])
    );
    assert!(read(&plain, Some("beauty")).unwrap_err().to_string().ends_with("its layers: (the file's own R, G, B)"));
    let hdr = std::fs::read(shared_hdri("blender-data_sunrise.hdr")).unwrap();
    assert!(read(&hdr, Some("beauty")).unwrap_err().to_string().contains("a Radiance HDR file has no layers"));
}

#[test]
fn a_later_part_of_a_multi_part_exr_is_read_and_sized_as_itself() {
    // Both parts have R, G, B of their own; the exr crate alone would read the first.
    let bytes = exr_of_parts(&[("beauty", (8, 4), [1.0; 3]), ("sky", (16, 8), [3.0, 2.0, 1.0])]);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("parts.exr");
    std::fs::write(&path, &bytes).unwrap();
    let first = lightrig::input::load(&path, &LoadOptions::default()).unwrap();
    assert_eq!((first.source.width, first.map.pixels[0], first.source.layer.as_deref()), (8, [1.0; 3], Some("beauty")));
    let options = LoadOptions { layer: Some("sky".into()), ..LoadOptions::default() };
    let sky = lightrig::input::load(&path, &options).unwrap();
    assert_eq!((sky.source.width, sky.source.height, sky.source.layer.as_deref()), (16, 8, Some("sky")));
    assert_eq!(sky.layers, ["beauty", "sky"]);
    assert!(sky.map.pixels.iter().all(|&p| p == [3.0, 2.0, 1.0]));
    // Batch mode budgets memory from the header of the part it will read.
    assert_eq!(lightrig::input::dimensions(&path, &LoadOptions::default()).unwrap(), (8, 4));
    assert_eq!(lightrig::input::dimensions(&path, &options).unwrap(), (16, 8));
}

#[test]
fn radiance_hdr_matches_the_exr_of_the_same_map() {
    let options = LoadOptions::default();
    let hdr = lightrig::input::load(&shared_hdri("blender-data_sunrise.hdr"), &options).unwrap();
    let exr = lightrig::input::load(&shared_hdri("blender-data_sunrise.exr"), &options).unwrap();
    assert_eq!(hdr.source.format, lightrig::input::Format::Hdr);
    let (a, b) = (hdr.map.energy(), exr.map.energy());
    for c in 0..3 {
        // RGBE keeps 8 bits of mantissa: about 0.4% per pixel, less on the sum.
        assert!((a[c] / b[c] - 1.0).abs() < 0.01, "channel {c}: {} vs {}", a[c], b[c]);
    }
    let params = Params { budget: Budget::Lights(1), ..Params::default() };
    let ra = extract(&hdr, &params, &|_| {}).unwrap();
    let rb = extract(&exr, &params, &|_| {}).unwrap();
    let (da, db) = (DVec3::from_array(ra.lights[0].direction), DVec3::from_array(rb.lights[0].direction));
    assert!(degrees_between(da, db) < 0.1);
}

/// "#?RGBE" is the other signature Radiance files carry (Blender and stb_image read both): such a
/// file reads as the same file signed "#?RADIANCE" does, dimensions from its header included.
#[test]
fn a_radiance_file_signed_rgbe_reads_as_one_signed_radiance() {
    let radiance = std::fs::read(shared_hdri("blender-data_sunrise.hdr")).unwrap();
    let signed_rgbe = [b"#?RGBE".as_slice(), radiance.strip_prefix(b"#?RADIANCE").expect("signed #?RADIANCE")].concat();
    let options = LoadOptions::default();
    let (a, b) = (load_bytes(&radiance, "a.hdr", &options).unwrap(), load_bytes(&signed_rgbe, "b.hdr", &options).unwrap());
    assert_eq!(b.source.format, lightrig::input::Format::Hdr);
    assert_eq!((a.map.grid.width, a.map.grid.height), (b.map.grid.width, b.map.grid.height));
    assert!(a.map.pixels == b.map.pixels, "the same pixels");
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("b.hdr"), &signed_rgbe).unwrap();
    assert_eq!(lightrig::input::dimensions(&dir.path().join("b.hdr"), &options).unwrap(), (1024, 512));
}

/// ACEScg → linear Rec. 709 (Bradford), as the ACES reference implementation publishes it: the
/// tests write maps in AP1 with its inverse, independently of the reader's own matrix.
const AP1_TO_REC709: [[f64; 3]; 3] = [[1.70505, -0.62179, -0.08326], [-0.13026, 1.14080, -0.01055], [-0.02400, -0.12897, 1.15297]];

fn times(m: [[f64; 3]; 3], p: [f32; 3]) -> [f32; 3] {
    m.map(|row| (0..3).map(|c| row[c] * f64::from(p[c])).sum::<f64>() as f32)
}

fn rec709_to_ap1() -> [[f64; 3]; 3] {
    let m = glam::DMat3::from_cols_array_2d(&AP1_TO_REC709).transpose().inverse().transpose();
    m.to_cols_array_2d()
}

/// An OpenEXR file of `pixels` (float RGB) with the `chromaticities` attribute `named`.
/// An OpenEXR file of `pixels` with a `chromaticities` attribute of `named`, and a
/// `colorInteropID` of `interop_id`, if given.
fn exr_naming(width: usize, height: usize, pixels: &[[f32; 3]], named: Option<[(f32, f32); 4]>, interop_id: Option<&str>) -> Vec<u8> {
    use exr::prelude::*;
    let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
        let [r, g, b] = pixels[p.y() * width + p.x()];
        (r, g, b)
    });
    let layer = Layer::new((width, height), LayerAttributes::default(), Encoding::FAST_LOSSLESS, channels);
    let mut image = Image::from_layer(layer);
    let v = |(x, y): (f32, f32)| Vec2(x, y);
    image.attributes.chromaticities =
        named.map(|n| exr::meta::attribute::Chromaticities { red: v(n[0]), green: v(n[1]), blue: v(n[2]), white: v(n[3]) });
    if let Some(id) = interop_id {
        image.attributes.other.insert(Text::from("colorInteropID"), AttributeValue::Text(Text::from(id)));
    }
    let mut bytes = std::io::Cursor::new(Vec::new());
    image.write().to_buffered(&mut bytes).unwrap();
    bytes.into_inner()
}

const AP1: [(f32, f32); 4] = [(0.713, 0.293), (0.165, 0.830), (0.128, 0.044), (0.32168, 0.33767)];

#[test]
fn an_acescg_exr_is_converted_to_the_rec709_it_was_made_from() {
    let original = lightrig::input::load(&shared_hdri("blender-data_sunrise.exr"), &LoadOptions::default()).unwrap();
    let (w, h) = (original.map.grid.width, original.map.grid.height);
    let ap1: Vec<[f32; 3]> = original.map.pixels.iter().map(|&p| times(rec709_to_ap1(), p)).collect();
    let loaded = load_bytes(&exr_naming(w, h, &ap1, Some(AP1), None), "aces.exr", &LoadOptions::default()).unwrap();
    assert_eq!(loaded.source.primaries.as_deref(), Some("ACEScg (AP1)"));
    let (a, b) = (loaded.map.energy(), original.map.energy());
    for c in 0..3 {
        // The published matrix is rounded to 5 places.
        assert!((a[c] / b[c] - 1.0).abs() < 2e-4, "channel {c}: {} vs {}", a[c], b[c]);
    }
    let params = Params { budget: Budget::Lights(16), ..Params::default() };
    let (from_aces, from_rec709) = (extract(&loaded, &params, &|_| {}).unwrap(), extract(&original, &params, &|_| {}).unwrap());
    // Values within the matrix's rounding place the same lights, give or take a cluster's edge.
    assert_eq!(from_aces.lights.len(), from_rec709.lights.len());
    for c in 0..3 {
        let (x, y) = (from_aces.energy.lights[c], from_rec709.energy.lights[c]);
        assert!((x / y - 1.0).abs() < 2e-4, "channel {c}: lights {x} vs {y}");
    }
    let brightest = |rig: &lightrig::rig::Rig| {
        let light = rig.lights.iter().max_by(|a, b| a.irradiance[1].total_cmp(&b.irradiance[1])).unwrap();
        DVec3::from_array(light.direction)
    };
    assert!(degrees_between(brightest(&from_aces), brightest(&from_rec709)) < 0.5);

    // Rec. 709's own chromaticities, as a writer stores them, change nothing.
    let rec709 = [(0.64, 0.33), (0.30, 0.60), (0.15, 0.06), (0.3127, 0.3290)];
    let same = load_bytes(&exr_naming(w, h, &original.map.pixels, Some(rec709), None), "709.exr", &LoadOptions::default()).unwrap();
    assert_eq!((same.source.primaries, same.map.pixels), (None, original.map.pixels));
}

#[test]
fn a_linear_color_interop_id_names_the_primaries_as_chromaticities_do() {
    // What Blender 5.0 writes in an ACEScg working space: the id, no chromaticities (measured).
    let (w, h) = (16, 8);
    let pixels = test_pixels(w, h);
    let load = |named, id| load_bytes(&exr_naming(w, h, &pixels, named, id), "id.exr", &LoadOptions::default()).unwrap();
    let (by_id, by_chromaticities) = (load(None, Some("lin_ap1_scene")), load(Some(AP1), None));
    assert_eq!(by_id.source.primaries.as_deref(), Some("ACEScg (AP1)"));
    // The same conversion, but for the attribute's f32 rounding of the chromaticities.
    let close = |a: &[f32; 3], b: &[f32; 3]| (0..3).all(|c| (a[c] - b[c]).abs() <= 1e-5 * (1.0 + b[c].abs()));
    assert!(by_id.map.pixels.iter().zip(&by_chromaticities.map.pixels).all(|(a, b)| close(a, b)));
    let plain = load(None, None);
    assert_ne!(by_id.map.pixels, plain.map.pixels);
    // Rec. 709's own id, an encoded space's, one unknown, and chromaticities beside the id: as stated.
    let rec709 = [(0.64, 0.33), (0.30, 0.60), (0.15, 0.06), (0.3127, 0.3290)];
    for (named, id) in
        [(None, "lin_rec709_scene"), (None, "srgb_rec709_display"), (None, "lin_unknown_scene"), (Some(rec709), "lin_ap1_scene")]
    {
        let loaded = load(named, Some(id));
        assert_eq!((loaded.source.primaries, &loaded.map.pixels), (None, &plain.map.pixels), "{id}");
    }
}

#[test]
fn a_radiance_primaries_line_is_converted_and_a_broken_one_refused() {
    let hdr = std::fs::read(shared_hdri("blender-data_sunrise.hdr")).unwrap();
    let plain = load_bytes(&hdr, "s.hdr", &LoadOptions::default()).unwrap();
    let aces = load_bytes(&sunrise_hdr_with(ACESCG_PRIMARIES), "a.hdr", &LoadOptions::default()).unwrap();
    assert_eq!(aces.source.primaries.as_deref(), Some("ACEScg (AP1)"));
    for (got, p) in aces.map.pixels.iter().zip(&plain.map.pixels) {
        let want = times(AP1_TO_REC709, *p).map(|c| c.max(0.0));
        let scale = p.iter().fold(f32::MIN_POSITIVE, |m, &c| m.max(c));
        assert!((0..3).all(|c| (got[c] - want[c]).abs() <= 1e-4 * scale), "{got:?} vs {want:?}");
    }
    let err = load_bytes(&sunrise_hdr_with("PRIMARIES= 0.64 0.33 0.30"), "b.hdr", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("PRIMARIES") && err.to_string().contains("eight numbers"), "{err}");
}

#[test]
fn a_radiance_exposure_and_colour_correction_are_recorded_and_the_pixels_read_as_stored() {
    let plain = load_bytes(&std::fs::read(shared_hdri("blender-data_sunrise.hdr")).unwrap(), "s.hdr", &LoadOptions::default()).unwrap();
    assert_eq!(plain.readings, []);
    // EXPOSURE= and COLORCORR= lines multiply (Radiance's file formats document), and a product
    // of 1 is none.
    for (lines, readings) in [
        ("EXPOSURE=4", vec![Reading::Exposure(4.0)]),
        ("EXPOSURE=2\nEXPOSURE= 2", vec![Reading::Exposure(4.0)]),
        ("EXPOSURE=2\nEXPOSURE=0.5", vec![]),
        ("COLORCORR= 2 1 0.5\nCOLORCORR= 1 3 1", vec![Reading::ColorCorrection([2.0, 3.0, 0.5])]),
        ("COLORCORR= 2 1 0.5\nCOLORCORR= 0.5 1 2", vec![]),
        ("EXPOSURE=4\nCOLORCORR= 1 1 2", vec![Reading::Exposure(4.0), Reading::ColorCorrection([1.0, 1.0, 2.0])]),
    ] {
        let loaded = load_bytes(&sunrise_hdr_with(lines), "e.hdr", &LoadOptions::default()).unwrap();
        assert_eq!(loaded.readings, readings, "{lines}");
        assert_eq!(loaded.map.pixels, plain.map.pixels, "{lines}");
    }
}

#[test]
fn pfm_reads_back_in_both_byte_orders_and_grey() {
    let (w, h) = (16, 8);
    let pixels = test_pixels(w, h);
    let le = pfm::encode(w, h, &pixels);
    assert_eq!(load_bytes(&le, "a.pfm", &LoadOptions::default()).unwrap().map.pixels, pixels);

    // Big-endian: positive scale, every float byte-swapped.
    let header_len = "PF\n16 8\n-1.0\n".len();
    let mut be = b"PF\n16 8\n1.0\n".to_vec();
    for chunk in le[header_len..].chunks_exact(4) {
        be.extend(chunk.iter().rev());
    }
    assert_eq!(load_bytes(&be, "b.pfm", &LoadOptions::default()).unwrap().map.pixels, pixels);

    let mut grey = b"Pf\n2 1\n-1.0\n".to_vec();
    grey.extend(3.5f32.to_le_bytes());
    grey.extend(0.25f32.to_le_bytes());
    let loaded = load_bytes(&grey, "g.pfm", &LoadOptions::default()).unwrap();
    assert_eq!(loaded.map.pixels, vec![[3.5; 3], [0.25; 3]]);
}

/// A PFM's scale is its samples' unit (pbrt-v4 and Mitsuba 3 multiply by its magnitude): the
/// map holds the samples times it, and says so; a scale of ±1 is none.
#[test]
fn a_pfm_scale_multiplies_its_samples() {
    let pixels = test_pixels(16, 8);
    let one = load_bytes(&pfm::encode(16, 8, &pixels), "one.pfm", &LoadOptions::default()).unwrap();
    assert_eq!(one.readings, []);
    let samples = &pfm::encode(16, 8, &pixels)["PF\n16 8\n-1.0\n".len()..];
    let scaled = load_bytes(&[b"PF\n16 8\n-0.25\n", samples].concat(), "quarter.pfm", &LoadOptions::default()).unwrap();
    assert_eq!(scaled.readings, [Reading::Scale(-0.25)]);
    assert_eq!(scaled.map.pixels, pixels.iter().map(|p| p.map(|c| c * 0.25)).collect::<Vec<_>>());
    let said: Vec<String> = scaled.read_as().collect();
    assert_eq!(said, ["PFM scale -0.25: its samples multiplied by 0.25, as pbrt and Mitsuba read them"]);
}

/// A PFM header whose scale line ends in more than one byte (a "\r\n", or text after the
/// scale) leaves bytes past the samples, every sample read shifted, as noise: refused, saying
/// how many bytes are over.
#[test]
fn a_pfm_longer_than_its_samples_is_refused_not_read_shifted() {
    let samples = pfm::encode(8, 4, &test_pixels(8, 4))["PF\n8 4\n-1.0\n".len()..].to_vec();
    for (header, over) in [("PF\r\n8 4\r\n-1.0\r\n", "1 byte"), ("PF\n8 4\n-1.0 extra\n", "6 bytes")] {
        let err = load_bytes(&[header.as_bytes(), &samples].concat(), "a.pfm", &LoadOptions::default()).unwrap_err().to_string();
        assert!(
            err.starts_with(&format!("PFM file has {over} past its 8x4 samples: its header must end in one white-space byte")),
            "{err}"
        );
    }
}

/// A broken PFM header is refused naming the field that is wrong.
#[test]
fn a_broken_pfm_header_is_refused_naming_its_field() {
    let two_texels = [0u8; 24];
    for (header, said) in [
        ("PFX\n2 1\n-1.0\n", "not a PFM file (expected PF or Pf)"),
        ("PF\n2.5 1\n-1.0\n", "PFM width is not a whole number"),
        ("PF\n2 -1\n-1.0\n", "PFM height is not a whole number"),
        ("PF\n2 1\nabc\n", "PFM scale is not a non-zero number"),
        ("PF\n2 1\n0\n", "PFM scale is not a non-zero number"),
        ("PF\n2 1\nnan\n", "PFM scale is not a non-zero number"),
        ("PF\n0 0\n-1.0\n", "image has no pixels (0x0)"),
    ] {
        let err = load_bytes(&[header.as_bytes(), &two_texels].concat(), "a.pfm", &LoadOptions::default()).unwrap_err();
        assert_eq!(err.to_string(), said, "{header:?}");
    }
    let err = load_bytes(b"PF\n2 1", "a.pfm", &LoadOptions::default()).unwrap_err();
    assert_eq!(err.to_string(), "truncated PFM header");
    let err = load_bytes(&[b"PF\n2 1\n-1.0\n".as_slice(), &two_texels[..10]].concat(), "a.pfm", &LoadOptions::default()).unwrap_err();
    assert_eq!(err.to_string(), "truncated PFM file: 10 of 24 sample bytes");
}

#[test]
fn truncated_files_fail_cleanly_at_many_lengths_and_say_so() {
    // A download cut short: once the magic bytes are whole, the error says "truncated" (not the
    // exr crate's "reference to missing bytes", nor what a header line cut in two seems to say).
    let exr = std::fs::read(shared_hdri("pmndrs-assets_warehouse.exr")).unwrap();
    let hdr = std::fs::read(shared_hdri("blender-data_sunrise.hdr")).unwrap();
    let pfm = pfm::encode(32, 16, &test_pixels(32, 16));
    for (name, bytes, magic) in [("exr", &exr, 4), ("hdr", &hdr, "#?RADIANCE".len()), ("pfm", &pfm, 2)] {
        let step = (bytes.len() / 97).max(1);
        for len in (0..bytes.len()).step_by(step).chain(0..200).chain([bytes.len() - 1]) {
            let Err(e) = load_bytes(&bytes[..len], name, &LoadOptions::default()) else {
                panic!("{name} truncated to {len} bytes was accepted")
            };
            if len >= magic {
                assert!(e.to_string().starts_with("truncated "), "{name} truncated to {len} bytes: {e}");
            }
        }
    }
}

#[test]
fn a_radiance_file_of_another_scanline_order_is_refused_by_name() {
    // Blender 5.0 reads these as if they were -Y H +X W (measured), a map upside down or mirrored.
    for order in ["+Y 2 +X 4", "-Y 2 -X 4", "+X 4 -Y 2"] {
        let hdr = [format!("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n{order}\n").as_bytes(), &[128, 64, 32, 129].repeat(8)].concat();
        let err = load_bytes(&hdr, "flipped.hdr", &LoadOptions::default()).unwrap_err();
        let named: String = order.split(' ').step_by(2).collect::<Vec<_>>().join(" ");
        assert!(err.to_string().starts_with("unsupported") && err.to_string().contains(&format!("Orientation {named}")), "{err}");
    }
}

#[test]
fn sizes_over_the_limit_are_refused_before_decoding() {
    let huge = b"PF\n100000 100000\n-1.0\n".to_vec();
    let err = load_bytes(&huge, "huge.pfm", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("over the limit"), "{err}");
    let hdr = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n".to_vec();
    let err = load_bytes(&hdr, "huge.hdr", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("over the limit"), "{err}");
    let small = LoadOptions { limits: Limits { max_pixels: 100 }, ..LoadOptions::default() };
    let exr = write_exr(64, 32, exr::prelude::Compression::ZIP16, false);
    assert!(load_bytes(&exr, "t.exr", &small).unwrap_err().to_string().contains("over the limit"));
}

#[test]
fn shapes_that_are_not_a_lat_long_need_to_be_told() {
    let square = pfm::encode(16, 16, &test_pixels(16, 16));
    let err = load_bytes(&square, "probe.pfm", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("--projection"), "{err}");
    let odd = pfm::encode(30, 16, &test_pixels(30, 16));
    let err = load_bytes(&odd, "odd.pfm", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("2:1"), "{err}");
    for (projection, named) in [(Projection::Angular, "an angular probe"), (Projection::Mirrorball, "a mirror-ball probe")] {
        let err = load_bytes(&odd, "odd.pfm", &LoadOptions { projection: Some(projection), ..LoadOptions::default() }).unwrap_err();
        assert!(err.to_string().contains(&format!("{named} must be square, this one is 30x16")), "{err}");
    }
    // Images lightrig does not read are named, the formats it reads listed; others are unknown.
    for (bytes, kind) in [
        (&b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR"[..], "a PNG image"),
        (b"\xff\xd8\xff\xe0\0\x10JFIF", "a JPEG image"),
        (b"II*\0\x08\0\0\0", "a TIFF image"),
        (b"GIF89a....", "a GIF image"),
        (b"RIFF\x24\0\0\0WEBPVP8 ", "a WebP image"),
        (b"\xabKTX 20\xbb\r\n\x1a\n", "a KTX 2 texture"),
        (b"DDS \x7c\0\0\0", "a DDS texture"),
    ] {
        let err = load_bytes(bytes, "x", &LoadOptions::default()).unwrap_err();
        assert_eq!(err.to_string(), format!("unsupported: {kind}: lightrig reads OpenEXR, Radiance HDR and PFM maps"));
    }
    // A rig file given for a map is JSON, as typed or saved by an editor (a byte-order mark, white
    // space first); JSON that is not an object is not a rig either.
    for rig in [&b"{\"schema\": \"lightrig/1\"}"[..], b"\xEF\xBB\xBF\r\n  {}", b"\t{"] {
        let err = load_bytes(rig, "rig.json", &LoadOptions::default()).unwrap_err();
        assert!(err.to_string().starts_with("JSON text, not a map: a rig file is written"), "{err}");
    }
    let list = load_bytes(b"[1, 2]", "list.json", &LoadOptions::default()).unwrap_err();
    assert!(list.to_string().contains("unknown magic bytes"), "{list}");
    let unknown = load_bytes(b"RIFF\x24\0\0\0WAVEfmt ", "x.wav", &LoadOptions::default()).unwrap_err();
    assert!(unknown.to_string().contains("unknown magic bytes"), "{unknown}");
}

#[test]
fn a_cropped_exr_is_read_as_its_data_window_and_says_so() {
    // Blender 5.0 shows a cropped file's data window alone, stretched over the sphere (measured):
    // so does lightrig, that the rig and the world agree, and it says so.
    let pixels = test_pixels(32, 16);
    let cropped = load_bytes(&cropped_exr(32, 16, (8, 4), &pixels), "cropped.exr", &LoadOptions::default()).unwrap();
    assert_eq!(cropped.readings, [Reading::Window("OpenEXR data window 32x16 at (8, 4) in a 64x32 display window".into())]);
    let whole = load_bytes(&write_exr(32, 16, exr::prelude::Compression::ZIP1, false), "whole.exr", &LoadOptions::default()).unwrap();
    assert_eq!(whole.readings, []);
    assert_eq!(cropped.map.pixels, whole.map.pixels);
    // A data window not 2:1 is refused with both windows named, not as a map of the wrong shape.
    let err = load_bytes(&cropped_exr(40, 16, (8, 4), &test_pixels(40, 16)), "odd.exr", &LoadOptions::default()).unwrap_err();
    let expected = "a lat-long map must be 2:1, this one is 40x16 (OpenEXR data window 40x16 at (8, 4) in a 64x32 display window, \
                    read as the data window alone, as Blender reads it)";
    assert_eq!(err.to_string(), expected);
}

/// Renders a sun-on-sky world into a probe of the given projection, 4×4 sub-samples per pixel.
fn probe_of_sun(projection: Projection, size: usize, centre: DVec3, radius_deg: f64) -> Vec<[f32; 3]> {
    let probe = Probe::new(projection, size);
    let cos_r = radius_deg.to_radians().cos();
    let n = 4;
    let mut pixels = vec![[0.0f32; 3]; size * size];
    for y in 0..size {
        for x in 0..size {
            let (mut sum, mut count) = (0.0, 0);
            for j in 0..n {
                for i in 0..n {
                    let a = (x as f64 + (i as f64 + 0.5) / n as f64) / size as f64 * 2.0 - 1.0;
                    let b = 1.0 - (y as f64 + (j as f64 + 0.5) / n as f64) / size as f64 * 2.0;
                    if let Some(d) = probe.dir_from_disk(a, b) {
                        sum += if d.dot(centre) >= cos_r { 200.0 } else { 1.0 };
                        count += 1;
                    }
                }
            }
            if count > 0 {
                pixels[y * size + x] = [(sum / count as f64) as f32; 3];
            }
        }
    }
    pixels
}

#[test]
fn angular_and_mirror_ball_probes_find_the_sun_where_it_is() {
    let centre = dir_az_el(-40.0, 25.0);
    for projection in [Projection::Angular, Projection::Mirrorball] {
        let size = 256;
        let bytes = pfm::encode(size, size, &probe_of_sun(projection, size, centre, 4.0));
        let options = LoadOptions { projection: Some(projection), ..LoadOptions::default() };
        let loaded = load_bytes(&bytes, "probe.pfm", &options).unwrap();
        assert_eq!(loaded.map.grid.width, 2 * loaded.map.grid.height);
        let params = Params { budget: Budget::Lights(1), ..Params::default() };
        let rig = extract(&loaded, &params, &|_| {}).unwrap();
        let found = DVec3::from_array(rig.lights[0].direction);
        assert!(degrees_between(found, centre) < 0.5, "{projection:?}: {}°", degrees_between(found, centre));
        // Energy of the resampled map is the probe's: 4π of sky plus the sun's extra.
        let disk = 2.0 * std::f64::consts::PI * (1.0 - 4f64.to_radians().cos());
        let want = 4.0 * std::f64::consts::PI + 199.0 * disk;
        assert!((rig.energy.map[0] / want - 1.0).abs() < 0.01, "{projection:?}: {} vs {want}", rig.energy.map[0]);
    }
}

/// Renders a sun-on-sky world into a cube map in OpenEXR's layout (`input::cube`) of
/// `face`-pixel faces: each pixel the sky plus the sun's share of its solid angle, from 4×4
/// sub-samples over the part of the face it covers.
fn cube_of_sun(face: usize, centre: DVec3, radius_deg: f64) -> Vec<[f32; 3]> {
    let cos_r = radius_deg.to_radians().cos();
    let extent = |i: usize| {
        let half = 1.0 / (face - 1) as f64;
        let c = 2.0 * i as f64 * half - 1.0;
        ((c - half).max(-1.0), (c + half).min(1.0))
    };
    let n = 4;
    let mut pixels = Vec::with_capacity(6 * face * face);
    for f in 0..6 {
        for y in 0..face {
            for x in 0..face {
                let ((a0, a1), (b0, b1)) = (extent(x), extent(y));
                let (mut inside, mut total) = (0.0, 0.0);
                for j in 0..n {
                    let b = b0 + (b1 - b0) * (j as f64 + 0.5) / n as f64;
                    for i in 0..n {
                        let a = a0 + (a1 - a0) * (i as f64 + 0.5) / n as f64;
                        let d = CubeMap::direction(f, a, b);
                        let w = d.length().powi(-3); // dΩ/dA on a face one unit out
                        total += w;
                        if d.normalize().dot(centre) >= cos_r {
                            inside += w;
                        }
                    }
                }
                pixels.push([(1.0 + 199.0 * inside / total) as f32; 3]);
            }
        }
    }
    pixels
}

/// `pixels` of `width × height` as a float OpenEXR file whose `envmap` attribute is `envmap`.
fn exr_with_envmap(width: usize, height: usize, pixels: &[[f32; 3]], envmap: exr::meta::attribute::EnvironmentMap) -> Vec<u8> {
    use exr::prelude::*;
    let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
        let [r, g, b] = pixels[p.y() * width + p.x()];
        (r, g, b)
    });
    let attributes = LayerAttributes { environment_map: Some(envmap), ..LayerAttributes::default() };
    let layer = Layer::new((width, height), attributes, Encoding::FAST_LOSSLESS, channels);
    let mut bytes = std::io::Cursor::new(Vec::new());
    Image::from_layer(layer).write().to_buffered(&mut bytes).unwrap();
    bytes.into_inner()
}

#[test]
fn a_cube_map_finds_the_sun_where_it_is_on_every_kind_of_face_point() {
    let face = 64;
    let cube = Projection::Cube;
    // A side face, a cube corner (1, 1, 1), near the zenith on the top face, the bottom face.
    for centre in [dir_az_el(-40.0, 25.0), dir_az_el(45.0, 35.26), dir_az_el(100.0, 80.0), dir_az_el(170.0, -60.0)] {
        let bytes = pfm::encode(face, 6 * face, &cube_of_sun(face, centre, 4.0));
        let loaded = load_bytes(&bytes, "cube.pfm", &LoadOptions { projection: Some(cube), ..LoadOptions::default() }).unwrap();
        assert_eq!((loaded.map.grid.width, loaded.map.grid.height), (4 * face, 2 * face));
        assert_eq!(loaded.source.projection, cube);
        let rig = extract(&loaded, &Params { budget: Budget::Lights(1), ..Params::default() }, &|_| {}).unwrap();
        let found = DVec3::from_array(rig.lights[0].direction);
        assert!(degrees_between(found, centre) < 0.3, "{centre}: {}°", degrees_between(found, centre));
        // The resampled map's energy is the cube's, exactly but for its f32 radiance, and so 4π
        // of sky plus the sun's extra to the sub-sampling's precision.
        let omega = CubeMap::new(face).pixel_solid_angles();
        let pixels = cube_of_sun(face, centre, 4.0);
        let exact: f64 = pixels.iter().zip(&omega).map(|(p, o)| p[0] as f64 * o).sum();
        assert!((rig.energy.map[0] / exact - 1.0).abs() < 1e-6, "{} vs {exact}", rig.energy.map[0]);
        let disk = 2.0 * std::f64::consts::PI * (1.0 - 4f64.to_radians().cos());
        let want = 4.0 * std::f64::consts::PI + 199.0 * disk;
        assert!((exact / want - 1.0).abs() < 0.01, "{exact} vs {want}");
    }
}

#[test]
fn an_exr_that_says_it_is_a_cube_map_is_read_as_one() {
    use exr::meta::attribute::EnvironmentMap;
    let face = 16;
    let pixels = cube_of_sun(face, dir_az_el(30.0, 10.0), 6.0);
    let told = load_bytes(
        &pfm::encode(face, 6 * face, &pixels),
        "cube.pfm",
        &LoadOptions { projection: Some(Projection::Cube), ..LoadOptions::default() },
    )
    .unwrap();
    let declared =
        load_bytes(&exr_with_envmap(face, 6 * face, &pixels, EnvironmentMap::Cube), "cube.exr", &LoadOptions::default()).unwrap();
    assert_eq!(declared.source.projection, Projection::Cube);
    assert_eq!(declared.map.pixels, told.map.pixels);
    // --projection says otherwise and wins; a declared lat-long is a lat-long.
    let latlong = LoadOptions { projection: Some(Projection::Latlong), ..LoadOptions::default() };
    let err = load_bytes(&exr_with_envmap(face, 6 * face, &pixels, EnvironmentMap::Cube), "cube.exr", &latlong).unwrap_err();
    assert!(err.to_string().contains("must be 2:1"), "{err}");
    let map = test_pixels(32, 16);
    let as_latlong =
        load_bytes(&exr_with_envmap(32, 16, &map, EnvironmentMap::LatitudeLongitude), "ll.exr", &LoadOptions::default()).unwrap();
    assert_eq!((as_latlong.source.projection, as_latlong.map.pixels), (Projection::Latlong, map));
    // A declared cube map of the wrong shape says where the claim came from.
    let err =
        load_bytes(&exr_with_envmap(32, 16, &test_pixels(32, 16), EnvironmentMap::Cube), "odd.exr", &LoadOptions::default()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "a cube map is six square faces stacked, N wide and 6N high (the file's envmap attribute says so); this one is 32x16"
    );
    // Six squares stacked, not declared: the user is asked, not guessed for.
    let err = load_bytes(&pfm::encode(face, 6 * face, &pixels), "strip.pfm", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("--projection cube") && err.to_string().contains("16x96"), "{err}");
    // The layouts lightrig does not read are named by their shape; another shape is only not 2:1.
    for (w, h, layout) in [
        (64, 48, " (the shape of a cube map's horizontal cross"),
        (48, 64, " (the shape of a cube map's vertical cross"),
        (96, 16, " (the shape of a cube map's faces side by side"),
        (64, 16, ""),
    ] {
        let err = load_bytes(&pfm::encode(w, h, &test_pixels(w, h)), "odd.pfm", &LoadOptions::default()).unwrap_err().to_string();
        assert!(err.starts_with(&format!("a lat-long map must be 2:1, this one is {w}x{h}{layout}")), "{err}");
        assert_eq!(err.contains("lightrig does not read"), !layout.is_empty(), "{err}");
    }
}

#[test]
fn resampled_maps_are_the_same_on_any_number_of_threads() {
    let cube = pfm::encode(32, 192, &cube_of_sun(32, dir_az_el(30.0, 10.0), 5.0));
    let probe = pfm::encode(64, 64, &probe_of_sun(Projection::Angular, 64, dir_az_el(-40.0, 25.0), 4.0));
    for (bytes, projection) in [(cube, Projection::Cube), (probe, Projection::Angular)] {
        let options = LoadOptions { projection: Some(projection), ..LoadOptions::default() };
        let on = |threads| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| load_bytes(&bytes, "map.pfm", &options).unwrap().map.pixels)
        };
        let one = on(1);
        assert_eq!(one, on(2), "{projection:?}");
        assert_eq!(one, on(3), "{projection:?}");
    }
}
