//! Shared edges are rasterized exactly once: a closed mesh of many jittered triangles,
//! drawn with additive blending, lights every pixel inside it exactly once — no cracks
//! (a pixel left at 0) and no double hits (a pixel at twice the colour).

use minigl::{Context, gl};

/// A small deterministic generator (xorshift), so the test needs no dependency.
struct Jitter(u64);

impl Jitter {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32 - 0.5
    }
}

/// How the mesh's grid is laid out in window coordinates.
struct Grid {
    /// Cells per side.
    n: usize,
    /// Window coordinate of the first grid line, and the cell size.
    lo: f32,
    cell: f32,
    /// Interior vertices move by up to ± this share of a cell (little enough that no
    /// triangle folds over); the outer boundary stays straight.
    jitter: f32,
    seed: u64,
}

fn mesh_pixels(mode: u32, size: usize, grid_layout: &Grid) -> Vec<[u8; 4]> {
    let Grid { n, lo, cell, jitter: amount, seed } = *grid_layout;
    let mut jitter = Jitter(seed);
    let mut grid = vec![[0.0f32; 2]; (n + 1) * (n + 1)];
    for j in 0..=n {
        for i in 0..=n {
            let interior = i > 0 && i < n && j > 0 && j < n;
            let (dx, dy) = if interior {
                (jitter.next() * 2.0 * amount, jitter.next() * 2.0 * amount)
            } else {
                (0.0, 0.0)
            };
            grid[j * (n + 1) + i] = [lo + (i as f32 + dx) * cell, lo + (j as f32 + dy) * cell];
        }
    }
    let ctx = Context::builder(size, size).build().unwrap();
    ctx.with(|gl| {
        gl.matrix_mode(gl::PROJECTION);
        gl.ortho(0.0, size as f64, 0.0, size as f64, -1.0, 1.0);
        gl.enable(gl::BLEND);
        gl.blend_func(gl::ONE, gl::ONE);
        gl.color4f(0.2, 0.2, 0.2, 0.2);
        let v = |gl: &mut minigl::Gl, i: usize, j: usize| {
            let p = grid[j * (n + 1) + i];
            gl.vertex4f(p[0], p[1], 0.0, 1.0);
        };
        match mode {
            gl::TRIANGLES => {
                gl.begin(gl::TRIANGLES);
                for j in 0..n {
                    for i in 0..n {
                        // Alternate the diagonal, and the winding, cell by cell.
                        if (i + j) % 2 == 0 {
                            for (a, b) in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)] {
                                v(gl, i + a, j + b);
                            }
                        } else {
                            for (a, b) in [(1, 0), (0, 0), (0, 1), (1, 0), (0, 1), (1, 1)] {
                                v(gl, i + a, j + b);
                            }
                        }
                    }
                }
                gl.end();
            }
            _ => {
                for j in 0..n {
                    gl.begin(gl::QUAD_STRIP);
                    for i in 0..=n {
                        v(gl, i, j);
                        v(gl, i, j + 1);
                    }
                    gl.end();
                }
            }
        }
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.framebuffer().front.to_vec()
    })
    .unwrap()
}

/// Every pixel whose centre lies in `inside` (a range of pixel indices on both axes) is
/// hit exactly once, every other pixel never.
fn check_exactly_once(pixels: &[[u8; 4]], size: usize, inside: std::ops::Range<usize>) {
    let once = [51u8; 4];
    for y in 0..size {
        for x in 0..size {
            let inside = inside.contains(&x) && inside.contains(&y);
            let p = pixels[y * size + x];
            let expected = if inside { once } else { [0; 4] };
            assert_eq!(
                p,
                expected,
                "pixel ({x}, {y}): {}",
                if p == [0; 4] { "a crack" } else { "hit twice or stray" }
            );
        }
    }
}

/// Jittered: the grid spans [5, 95]², whose edges lie between pixel centres.
fn jittered(seed: u64) -> Grid {
    Grid { n: 24, lo: 5.0, cell: 90.0 / 24.0, jitter: 0.15, seed }
}

/// Regular, with every grid line and every diagonal through pixel centres: each shared
/// edge is a tie the rule must break one way. The grid spans [4.5, 92.5]²; the bottom
/// and left boundary centres belong to the mesh, the top and right ones do not.
const ON_CENTRES: Grid = Grid { n: 22, lo: 4.5, cell: 4.0, jitter: 0.0, seed: 1 };

#[test]
fn a_jittered_triangle_mesh_covers_each_pixel_once() {
    for seed in [1, 7, 12345] {
        check_exactly_once(&mesh_pixels(gl::TRIANGLES, 100, &jittered(seed)), 100, 5..95);
    }
}

#[test]
fn edges_through_pixel_centres_are_drawn_once() {
    check_exactly_once(&mesh_pixels(gl::TRIANGLES, 100, &ON_CENTRES), 100, 4..92);
    check_exactly_once(&mesh_pixels(gl::QUAD_STRIP, 100, &ON_CENTRES), 100, 4..92);
}

#[test]
fn quad_strips_of_the_same_mesh_cover_each_pixel_once() {
    check_exactly_once(&mesh_pixels(gl::QUAD_STRIP, 100, &jittered(99)), 100, 5..95);
}
