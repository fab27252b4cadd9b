//! The fill's choice of what to draw (GL-free): the resolve's marks grouped into
//! [`FILL_TILE`] tiles (llvmpipe shades 4x4 blocks, so smaller tiles would cost the same),
//! the tiles new pixels need and as many topping up as their budget allows, merged into
//! runs for instanced quads.

use super::fill::{FILL_BUDGET, FILL_SAMPLES, FILL_TILE};

/// What the resolve marked in a tile: a pixel new to the history, or only pixels the fill
/// drew before that are still topping up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Tile {
    None,
    TopUp,
    New,
}

/// The [`FILL_TILE`] tiles of `marks` (rows of `size[0]`, bottom first; 255 new, 128
/// topping up), row by row, with the tile grid's width.
pub(super) fn tiles(marks: &[u8], size: [u32; 2]) -> (Vec<Tile>, u32) {
    let [w, h] = size;
    let (tw, th) = (w.div_ceil(FILL_TILE), h.div_ceil(FILL_TILE));
    let mut tiles = vec![Tile::None; (tw * th) as usize];
    for (i, m) in marks.iter().enumerate().take((w * h) as usize) {
        let mark = match *m {
            192.. => Tile::New,
            64.. => Tile::TopUp,
            _ => continue,
        };
        let (x, y) = (i as u32 % w, i as u32 / w);
        let t = &mut tiles[((y / FILL_TILE) * tw + x / FILL_TILE) as usize];
        if *t != Tile::New {
            *t = mark;
        }
    }
    (tiles, tw)
}

/// Pixels in tile `i` of a grid `tw` wide over `size` (the last row and column may be cut).
pub(super) fn tile_area(i: usize, tw: u32, size: [u32; 2]) -> u64 {
    let (tx, ty) = (i as u32 % tw, i as u32 / tw);
    let side = |t: u32, n: u32| u64::from(((t + 1) * FILL_TILE).min(n) - t * FILL_TILE);
    side(tx, size[0]) * side(ty, size[1])
}

/// Which tiles the fill draws and with how many samples, for a frame of `low` pixels: the
/// most of [`fill_samples`] over every tile with a new pixel, then as many tiles topping up
/// as `top_up` pixels (tiles times samples) allow at that count, from tile `start` on (the
/// frame turns it, so a large area is topped up in turns). No samples: nothing is drawn.
pub(super) fn choose(
    (tiles, tw): (&[Tile], u32),
    size: [u32; 2],
    (low, top_up): (u64, u64),
    start: usize,
) -> (Vec<bool>, usize) {
    let nothing = (vec![false; tiles.len()], 0);
    let new_area: u64 = (0..tiles.len())
        .filter(|i| tiles[*i] == Tile::New)
        .map(|i| tile_area(i, tw, size))
        .sum();
    let topping = top_up > 0 && tiles.contains(&Tile::TopUp);
    if new_area == 0 && !topping {
        return nothing;
    }
    let samples = fill_samples(new_area.max(1), low);
    if samples == 0 {
        return nothing;
    }
    let mut chosen: Vec<bool> = tiles.iter().map(|t| *t == Tile::New).collect();
    let mut left = top_up;
    for k in 0..tiles.len() {
        let i = (start + k) % tiles.len();
        if tiles[i] != Tile::TopUp {
            continue;
        }
        let cost = tile_area(i, tw, size) * samples as u64;
        if cost > left {
            break;
        }
        left -= cost;
        chosen[i] = true;
    }
    if chosen.contains(&true) {
        (chosen, samples)
    } else {
        nothing
    }
}

/// The regions ([x0, y0, x1, y1], pixels) covering the `chosen` tiles of a grid `tw` wide
/// over `size`: runs along each tile row, runs of the same columns in consecutive rows merged.
pub(super) fn runs(chosen: &[bool], tw: u32, size: [u32; 2]) -> Vec<[u32; 4]> {
    let [w, h] = size;
    let th = chosen.len() as u32 / tw.max(1);
    let mut out: Vec<[u32; 4]> = Vec::new();
    for ty in 0..th {
        let mut tx = 0;
        while tx < tw {
            if !chosen[(ty * tw + tx) as usize] {
                tx += 1;
                continue;
            }
            let start = tx;
            while tx < tw && chosen[(ty * tw + tx) as usize] {
                tx += 1;
            }
            let (x0, x1) = (start * FILL_TILE, (tx * FILL_TILE).min(w));
            let (y0, y1) = (ty * FILL_TILE, ((ty + 1) * FILL_TILE).min(h));
            match out
                .iter_mut()
                .find(|r| r[0] == x0 && r[2] == x1 && r[3] == y0)
            {
                Some(r) => r[3] = y1,
                None => out.push([x0, y0, x1, y1]),
            }
        }
    }
    out
}

/// How many samples the fill draws over `area` pixels for a frame of `low` pixels: the
/// most of [`FILL_SAMPLES`], 2 and 1 within [`FILL_BUDGET`], else none.
pub fn fill_samples(area: u64, low: u64) -> usize {
    let budget = FILL_BUDGET * low as f64;
    [FILL_SAMPLES, 2, 1]
        .into_iter()
        .find(|s| area > 0 && (area * *s as u64) as f64 <= budget)
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The runs covering every tile with a mark.
    fn regions(marks: &[u8], size: [u32; 2]) -> Vec<[u32; 4]> {
        let (tiles, tw) = tiles(marks, size);
        let all: Vec<bool> = tiles.iter().map(|t| *t != Tile::None).collect();
        runs(&all, tw, size)
    }

    #[test]
    fn regions_cover_the_tiles_with_marks_and_nothing_else() {
        // 4 x 3 tiles, the last column and row one pixel.
        let t = FILL_TILE;
        let (w, h) = (3 * t + 1, 2 * t + 1);
        let mut marks = vec![0u8; (w * h) as usize];
        let mut set = |x: u32, y: u32| marks[(y * w + x) as usize] = 255;
        set(1, 1); // tile (0, 0)
        set(t + 1, 1); // tile (1, 0): one run with (0, 0)
        set(t + 1, t + 1); // tile (1, 1)
        set(t + 2, 2 * t); // tile (1, 2): merged with (1, 1)
        set(3 * t, 2 * t); // tile (3, 2)
        assert_eq!(
            regions(&marks, [w, h]),
            vec![[0, 0, 2 * t, t], [t, t, 2 * t, h], [3 * t, 2 * t, w, h]]
        );
        assert!(regions(&vec![0; (w * h) as usize], [w, h]).is_empty());
    }

    #[test]
    fn new_tiles_come_first_then_top_ups_within_their_budget_from_start() {
        use Tile::{New, None as No, TopUp as Up};
        let side = 4 * FILL_TILE;
        let size = [side, FILL_TILE];
        let px = u64::from(FILL_TILE * FILL_TILE);
        // The new pixels' budget: 8 tiles' pixels a sample (FILL_BUDGET of `low`).
        let low = (8.0 * px as f64 / FILL_BUDGET) as u64;
        let (one, two) = (4 * px, 8 * px); // one or two tiles at 4 samples
                                           // Tiles, top-up budget, start; the tiles drawn and their samples.
        type Case = ([Tile; 4], u64, usize, Vec<bool>, usize);
        let cases: [Case; 7] = [
            // One new tile: 4 samples; one tile's top-up.
            ([New, Up, Up, No], one, 0, vec![true, true, false, false], 4),
            // The same from tile 2 on: the next tile in turn.
            ([New, Up, Up, No], one, 2, vec![true, false, true, false], 4),
            // No top-up budget: the new tile only.
            ([New, Up, Up, No], 0, 0, vec![true, false, false, false], 4),
            // Only tiles topping up: the most samples, as many as fit, wrapping round.
            ([Up, Up, Up, Up], two, 3, vec![true, false, false, true], 4),
            // ... and none without a budget, or without a tile topping up.
            ([Up, Up, Up, Up], 0, 0, vec![false; 4], 0),
            ([No, No, No, No], two, 0, vec![false; 4], 0),
            // Four new tiles: 2 samples fit their budget, and top-ups are drawn at 2.
            ([New, New, New, New], two, 0, vec![true; 4], 2),
        ];
        for (tiles, top_up, start, want, samples) in cases {
            assert_eq!(
                choose((&tiles, 4), size, (low, top_up), start),
                (want, samples),
                "{tiles:?} from {start}, top-up {top_up}"
            );
        }
        // New tiles over the budget at one sample: nothing is drawn, top-ups neither.
        let tiles = [New, New, Up, Up];
        let r = choose((&tiles, 4), size, (px, two), 0);
        assert_eq!(r, (vec![false; 4], 0));
    }

    #[test]
    fn marks_give_each_tile_its_class() {
        let t = FILL_TILE;
        let size = [2 * t, t];
        let mut marks = vec![0u8; (2 * t * t) as usize];
        marks[0] = 128; // tile 0: topping up
        marks[1] = 255; // and new: new wins
        marks[(t + 1) as usize] = 128; // tile 1: topping up
        assert_eq!(tiles(&marks, size), (vec![Tile::New, Tile::TopUp], 2));
        marks[0] = 30; // noise under a half mark is none
        marks[1] = 0;
        assert_eq!(tiles(&marks, size).0, vec![Tile::None, Tile::TopUp]);
    }

    #[test]
    fn the_fill_draws_the_most_samples_its_budget_allows() {
        let low = 1000;
        for (area, want) in [
            (0, 0),
            (100, 4),
            (125, 4),
            (126, 2),
            (250, 2),
            (251, 1),
            (500, 1),
            (501, 0),
        ] {
            assert_eq!(fill_samples(area, low), want, "{area} px");
        }
    }
}
