//! Labels on the pictures `compare` writes: a 5 × 7 bitmap font in the style of the HD44780
//! character generator's, so that a contact sheet says which method and light count each
//! picture is without a caption beside it.

use image::{Rgb, RgbImage};

/// Height of a line of text in pixels; each character is [`ADVANCE`] wide (5 and a space).
pub const HEIGHT: usize = 7;
/// Horizontal advance per character.
pub const ADVANCE: usize = 6;

/// The glyphs, one string per row, `#` lit.
const GLYPHS: [(char, [&str; HEIGHT]); 51] = [
    (' ', [".....", ".....", ".....", ".....", ".....", ".....", "....."]),
    ('0', [".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."]),
    ('1', ["..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."]),
    ('2', [".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"]),
    ('3', ["#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."]),
    ('4', ["...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."]),
    ('5', ["#####", "#....", "####.", "....#", "....#", "#...#", ".###."]),
    ('6', ["..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."]),
    ('7', ["#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."]),
    ('8', [".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."]),
    ('9', [".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."]),
    ('a', [".....", ".....", ".###.", "....#", ".####", "#...#", ".####"]),
    ('b', ["#....", "#....", "#.##.", "##..#", "#...#", "#...#", "####."]),
    ('c', [".....", ".....", ".###.", "#....", "#....", "#...#", ".###."]),
    ('d', ["....#", "....#", ".##.#", "#..##", "#...#", "#...#", ".####"]),
    ('e', [".....", ".....", ".###.", "#...#", "#####", "#....", ".###."]),
    ('f', ["..##.", ".#..#", ".#...", "###..", ".#...", ".#...", ".#..."]),
    ('g', [".....", ".####", "#...#", "#...#", ".####", "....#", ".###."]),
    ('h', ["#....", "#....", "#.##.", "##..#", "#...#", "#...#", "#...#"]),
    ('i', ["..#..", ".....", ".##..", "..#..", "..#..", "..#..", ".###."]),
    ('j', ["...#.", ".....", "..##.", "...#.", "...#.", "#..#.", ".##.."]),
    ('k', ["#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#."]),
    ('l', [".##..", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."]),
    ('m', [".....", ".....", "##.#.", "#.#.#", "#.#.#", "#...#", "#...#"]),
    ('n', [".....", ".....", "#.##.", "##..#", "#...#", "#...#", "#...#"]),
    ('o', [".....", ".....", ".###.", "#...#", "#...#", "#...#", ".###."]),
    ('p', [".....", ".....", "####.", "#...#", "####.", "#....", "#...."]),
    ('q', [".....", ".....", ".##.#", "#..##", ".####", "....#", "....#"]),
    ('r', [".....", ".....", "#.##.", "##..#", "#....", "#....", "#...."]),
    ('s', [".....", ".....", ".###.", "#....", ".###.", "....#", "####."]),
    ('t', [".#...", ".#...", "###..", ".#...", ".#...", ".#..#", "..##."]),
    ('u', [".....", ".....", "#...#", "#...#", "#...#", "#..##", ".##.#"]),
    ('v', [".....", ".....", "#...#", "#...#", "#...#", ".#.#.", "..#.."]),
    ('w', [".....", ".....", "#...#", "#...#", "#.#.#", "#.#.#", ".#.#."]),
    ('x', [".....", ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#"]),
    ('y', [".....", ".....", "#...#", "#...#", ".####", "....#", ".###."]),
    ('z', [".....", ".....", "#####", "...#.", "..#..", ".#...", "#####"]),
    ('N', ["#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"]),
    ('%', ["##...", "##..#", "...#.", "..#..", ".#...", "#..##", "...##"]),
    ('.', [".....", ".....", ".....", ".....", ".....", ".##..", ".##.."]),
    (',', [".....", ".....", ".....", ".....", ".##..", "..#..", ".#..."]),
    ('-', [".....", ".....", ".....", "#####", ".....", ".....", "....."]),
    ('=', [".....", ".....", "#####", ".....", "#####", ".....", "....."]),
    (':', [".....", ".##..", ".##..", ".....", ".##..", ".##..", "....."]),
    ('\'', [".##..", "..#..", ".#...", ".....", ".....", ".....", "....."]),
    ('(', ["...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."]),
    (')', [".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."]),
    ('/', [".....", "....#", "...#.", "..#..", ".#...", "#....", "....."]),
    ('|', ["..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."]),
    ('<', ["...#.", "..#..", ".#...", "#....", ".#...", "..#..", "...#."]),
    ('>', [".#...", "..#..", "...#.", "....#", "...#.", "..#..", ".#..."]),
];

/// Width in pixels of `text` drawn by [`draw`] (no trailing space).
pub fn width(text: &str) -> usize {
    (text.chars().count() * ADVANCE).saturating_sub(1)
}

/// Draws `text` with its top-left corner at (`x`, `y`) in `colour`, clipped to the image.
/// Panics on a character the font lacks: labels are the program's own strings, so that is a bug.
pub fn draw(image: &mut RgbImage, x: usize, y: usize, text: &str, colour: [u8; 3]) {
    for (i, c) in text.chars().enumerate() {
        let rows = glyph(c).unwrap_or_else(|| panic!("no glyph for {c:?} in {text:?}"));
        for (dy, row) in rows.iter().enumerate() {
            for (dx, _) in row.bytes().enumerate().filter(|&(_, b)| b == b'#') {
                let (px, py) = ((x + i * ADVANCE + dx) as u32, (y + dy) as u32);
                if px < image.width() && py < image.height() {
                    image.put_pixel(px, py, Rgb(colour));
                }
            }
        }
    }
}

/// Draws `text` on a filled box one pixel wider all round, so that it reads on any picture.
pub fn draw_boxed(image: &mut RgbImage, x: usize, y: usize, text: &str, colour: [u8; 3], background: [u8; 3]) {
    for py in y..y + HEIGHT + 2 {
        for px in x..x + width(text) + 2 {
            if (px as u32) < image.width() && (py as u32) < image.height() {
                image.put_pixel(px as u32, py as u32, Rgb(background));
            }
        }
    }
    draw(image, x + 1, y + 1, text, colour);
}

fn glyph(c: char) -> Option<&'static [&'static str; HEIGHT]> {
    GLYPHS.iter().find(|(g, _)| *g == c).map(|(_, rows)| rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_glyph_is_five_by_seven_and_distinct() {
        for (c, rows) in &GLYPHS {
            assert!(rows.iter().all(|r| r.len() == 5 && r.bytes().all(|b| b == b'#' || b == b'.')), "{c:?}");
        }
        for (i, (a, ra)) in GLYPHS.iter().enumerate() {
            for (b, rb) in &GLYPHS[i + 1..] {
                assert_ne!(a, b, "{a:?} twice");
                assert_ne!(ra, rb, "{a:?} and {b:?} look the same");
            }
        }
    }

    #[test]
    #[should_panic(expected = "no glyph")]
    fn a_character_without_a_glyph_is_a_bug() {
        draw(&mut RgbImage::new(8, 8), 0, 0, "Ω", [255; 3]);
    }

    #[test]
    fn text_is_drawn_where_asked_and_clipped_at_the_edge() {
        let mut image = RgbImage::from_pixel(20, 10, Rgb([0; 3]));
        draw(&mut image, 1, 2, "1", [255; 3]);
        // The "1": its top pixel at column 2 of the glyph, its base three pixels wide.
        assert_eq!(image.get_pixel(1 + 2, 2).0, [255; 3]);
        assert_eq!((1..4).filter(|&dx| image.get_pixel(1 + dx, 2 + 6).0 == [255; 3]).count(), 3);
        assert_eq!(image.pixels().filter(|p| p.0 == [255; 3]).count(), 10);
        // Three characters from x = 10 run off the 20-pixel image without panicking.
        draw(&mut image, 10, 5, "888", [9; 3]);
        assert!(image.pixels().any(|p| p.0 == [9; 3]));
        assert_eq!(width("888"), 17);
    }
}
