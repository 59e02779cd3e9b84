//! Polygon rasterization state and stages (GL 2.1 §3.5): front face and culling, polygon
//! mode with edge flags, polygon offset, polygon stipple; their queries, errors and
//! attribute groups.

use minigl::gl;
use minigl::{Context, Gl};

const SIZE: usize = 32;

/// One GL command applied to a state machine, for tables of error cases.
type GlCall = dyn Fn(&mut Gl);

fn with_gl<R>(f: impl FnOnce(&mut Gl) -> R) -> R {
    let ctx = Context::builder(SIZE, SIZE).depth_stencil(24, 8).build().unwrap();
    ctx.with(f).unwrap()
}

/// Runs `f` in a window-aligned orthographic projection (one unit a pixel), checks no
/// error happened and returns the colour buffer, bottom row first.
fn render(f: impl FnOnce(&mut Gl)) -> Vec<[u8; 4]> {
    with_gl(|gl| {
        pixel_ortho(gl);
        f(gl);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.framebuffer().front.to_vec()
    })
}

fn pixel_ortho(gl: &mut Gl) {
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
}

fn lit(pixels: &[[u8; 4]]) -> usize {
    pixels.iter().filter(|p| **p != [0; 4]).count()
}

fn at(pixels: &[[u8; 4]], x: usize, y: usize) -> [u8; 4] {
    pixels[y * SIZE + x]
}

fn ints<const N: usize>(gl: &mut Gl, pname: u32) -> [i32; N] {
    let mut v = [0; N];
    gl.get_integerv(pname, &mut v);
    v
}

fn float(gl: &mut Gl, pname: u32) -> f32 {
    let mut v = [0.0];
    gl.get_floatv(pname, &mut v);
    v[0]
}

/// A counter-clockwise triangle (in window coordinates) off the pixel centres.
fn ccw_triangle(gl: &mut Gl) {
    gl.begin(gl::TRIANGLES);
    gl.vertex4f(2.2, 2.3, 0.0, 1.0);
    gl.vertex4f(28.1, 3.4, 0.0, 1.0);
    gl.vertex4f(14.6, 27.7, 0.0, 1.0);
    gl.end();
}

fn cw_triangle(gl: &mut Gl) {
    gl.begin(gl::TRIANGLES);
    gl.vertex4f(2.2, 2.3, 0.0, 1.0);
    gl.vertex4f(14.6, 27.7, 0.0, 1.0);
    gl.vertex4f(28.1, 3.4, 0.0, 1.0);
    gl.end();
}

#[test]
fn initial_state_and_queries() {
    with_gl(|gl| {
        assert_eq!(gl.get_integer(gl::FRONT_FACE), gl::CCW as i32);
        assert_eq!(gl.get_integer(gl::CULL_FACE_MODE), gl::BACK as i32);
        assert_eq!(ints::<2>(gl, gl::POLYGON_MODE), [gl::FILL as i32; 2]);
        assert_eq!((float(gl, gl::POLYGON_OFFSET_FACTOR), float(gl, gl::POLYGON_OFFSET_UNITS)), (0.0, 0.0));
        for cap in [gl::CULL_FACE, gl::POLYGON_STIPPLE, gl::POLYGON_OFFSET_FILL, gl::POLYGON_OFFSET_LINE] {
            assert_eq!(gl.is_enabled(cap), gl::FALSE);
        }
        let mut pattern = [0u8; 128];
        gl.get_polygon_stipple(&mut pattern);
        assert_eq!(pattern, [0xFF; 128]);

        gl.front_face(gl::CW);
        gl.cull_face(gl::FRONT_AND_BACK);
        gl.polygon_mode(gl::FRONT, gl::LINE);
        gl.polygon_mode(gl::BACK, gl::POINT);
        gl.polygon_offset(1.5, -2.0);
        assert_eq!(gl.get_integer(gl::FRONT_FACE), gl::CW as i32);
        assert_eq!(gl.get_integer(gl::CULL_FACE_MODE), gl::FRONT_AND_BACK as i32);
        assert_eq!(ints::<2>(gl, gl::POLYGON_MODE), [gl::LINE as i32, gl::POINT as i32]);
        assert_eq!((float(gl, gl::POLYGON_OFFSET_FACTOR), float(gl, gl::POLYGON_OFFSET_UNITS)), (1.5, -2.0));
        // Units round to the nearest integer in integer queries.
        assert_eq!(gl.get_integer(gl::POLYGON_OFFSET_UNITS), -2);
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        assert_eq!(ints::<2>(gl, gl::POLYGON_MODE), [gl::FILL as i32; 2]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn bad_enums_and_begin_end_are_errors_that_change_nothing() {
    with_gl(|gl| {
        let cases: [(&GlCall, u32); 6] = [
            (&|gl| gl.front_face(gl::FRONT), gl::INVALID_ENUM),
            (&|gl| gl.cull_face(gl::CCW), gl::INVALID_ENUM),
            (&|gl| gl.cull_face(gl::FRONT_LEFT), gl::INVALID_ENUM),
            (&|gl| gl.polygon_mode(gl::FRONT_LEFT, gl::LINE), gl::INVALID_ENUM),
            (&|gl| gl.polygon_mode(gl::FRONT, gl::TRIANGLES), gl::INVALID_ENUM),
            (&|gl| gl.polygon_mode(gl::FRONT_AND_BACK, gl::POLYGON), gl::INVALID_ENUM),
        ];
        for (call, error) in cases {
            call(gl);
            assert_eq!(gl.get_error(), error);
        }
        assert_eq!(gl.get_integer(gl::FRONT_FACE), gl::CCW as i32);
        assert_eq!(gl.get_integer(gl::CULL_FACE_MODE), gl::BACK as i32);
        assert_eq!(ints::<2>(gl, gl::POLYGON_MODE), [gl::FILL as i32; 2]);

        let inside: [&GlCall; 6] = [
            &|gl| gl.front_face(gl::CW),
            &|gl| gl.cull_face(gl::FRONT),
            &|gl| gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE),
            &|gl| gl.polygon_offset(1.0, 1.0),
            &|gl| gl.polygon_stipple(&[0; 128]),
            &|gl| gl.get_polygon_stipple(&mut [0; 128]),
        ];
        for call in inside {
            gl.begin(gl::TRIANGLES);
            call(gl);
            gl.end();
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        }
        assert_eq!(gl.get_integer(gl::FRONT_FACE), gl::CCW as i32);
        assert_eq!(gl.get_integer(gl::CULL_FACE_MODE), gl::BACK as i32);
        assert_eq!(ints::<2>(gl, gl::POLYGON_MODE), [gl::FILL as i32; 2]);
        assert_eq!(float(gl, gl::POLYGON_OFFSET_FACTOR), 0.0);
        let mut pattern = [0u8; 128];
        gl.get_polygon_stipple(&mut pattern);
        assert_eq!(pattern, [0xFF; 128]);

        // A pattern shorter than the unpack modes need: nothing read.
        gl.polygon_stipple(&[0; 127]);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        gl.get_polygon_stipple(&mut pattern);
        assert_eq!(pattern, [0xFF; 128]);
        // C null pointers.
        unsafe { gl.polygon_stipple_raw(std::ptr::null()) };
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        unsafe { gl.get_polygon_stipple_raw(std::ptr::null_mut()) };
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
    })
}

#[test]
fn polygon_groups_push_and_pop() {
    with_gl(|gl| {
        let mut pattern = [0x0Fu8; 128];
        gl.push_attrib(gl::POLYGON_BIT | gl::POLYGON_STIPPLE_BIT);
        gl.front_face(gl::CW);
        gl.cull_face(gl::FRONT);
        gl.polygon_mode(gl::BACK, gl::LINE);
        gl.polygon_offset(2.0, 3.0);
        gl.enable(gl::CULL_FACE);
        gl.enable(gl::POLYGON_OFFSET_LINE);
        gl.enable(gl::POLYGON_STIPPLE);
        gl.polygon_stipple(&pattern);
        // GL_POLYGON_BIT alone keeps the stipple pattern.
        gl.push_attrib(gl::POLYGON_BIT);
        gl.polygon_stipple(&[0x33; 128]);
        gl.front_face(gl::CCW);
        gl.pop_attrib();
        assert_eq!(gl.get_integer(gl::FRONT_FACE), gl::CW as i32);
        gl.get_polygon_stipple(&mut pattern);
        assert_eq!(pattern, [0x33; 128]);
        gl.pop_attrib();
        assert_eq!(gl.get_integer(gl::FRONT_FACE), gl::CCW as i32);
        assert_eq!(gl.get_integer(gl::CULL_FACE_MODE), gl::BACK as i32);
        assert_eq!(ints::<2>(gl, gl::POLYGON_MODE), [gl::FILL as i32; 2]);
        assert_eq!(float(gl, gl::POLYGON_OFFSET_UNITS), 0.0);
        for cap in [gl::CULL_FACE, gl::POLYGON_OFFSET_LINE, gl::POLYGON_STIPPLE] {
            assert_eq!(gl.is_enabled(cap), gl::FALSE);
        }
        gl.get_polygon_stipple(&mut pattern);
        assert_eq!(pattern, [0xFF; 128]);
        // GL_ENABLE_BIT carries the enables but not the modes.
        gl.push_attrib(gl::ENABLE_BIT);
        gl.enable(gl::CULL_FACE);
        gl.cull_face(gl::FRONT);
        gl.pop_attrib();
        assert_eq!(gl.is_enabled(gl::CULL_FACE), gl::FALSE);
        assert_eq!(gl.get_integer(gl::CULL_FACE_MODE), gl::FRONT as i32);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn culling_follows_front_face_and_cull_mode() {
    let drawn = |front: u32, cull: Option<u32>, draw: fn(&mut Gl)| {
        lit(&render(|gl| {
            gl.front_face(front);
            if let Some(mode) = cull {
                gl.enable(gl::CULL_FACE);
                gl.cull_face(mode);
            }
            draw(gl)
        })) > 0
    };
    for (front, ccw_is_front) in [(gl::CCW, true), (gl::CW, false)] {
        assert!(drawn(front, None, ccw_triangle) && drawn(front, None, cw_triangle));
        assert_eq!(drawn(front, Some(gl::BACK), ccw_triangle), ccw_is_front);
        assert_eq!(drawn(front, Some(gl::BACK), cw_triangle), !ccw_is_front);
        assert_eq!(drawn(front, Some(gl::FRONT), ccw_triangle), !ccw_is_front);
        assert_eq!(drawn(front, Some(gl::FRONT), cw_triangle), ccw_is_front);
        assert!(!drawn(front, Some(gl::FRONT_AND_BACK), ccw_triangle));
        assert!(!drawn(front, Some(gl::FRONT_AND_BACK), cw_triangle));
    }
}

#[test]
fn strips_keep_one_orientation_and_quads_one_face() {
    // A strip's triangles alternate winding in vertex order, but the strip faces one
    // way: back-face culling keeps all of it (or none).
    let strip = |gl: &mut Gl| {
        gl.begin(gl::TRIANGLE_STRIP);
        for i in 0..6 {
            gl.vertex4f(2.3 + i as f32 * 5.0, if i % 2 == 0 { 3.4 } else { 26.6 }, 0.0, 1.0);
        }
        gl.end();
    };
    let all = lit(&render(strip));
    assert!(all > 200);
    let kept = lit(&render(|gl| {
        gl.enable(gl::CULL_FACE);
        gl.cull_face(gl::FRONT);
        strip(gl)
    }));
    let culled = lit(&render(|gl| {
        gl.enable(gl::CULL_FACE);
        strip(gl)
    }));
    assert_eq!((kept, culled), (all, 0));
}

#[test]
fn facing_of_a_polygon_through_the_eye_plane_is_its_visible_parts() {
    // One vertex behind the eye: projected naively the triangle is counter-clockwise,
    // but its visible part (in front of the eye) is clockwise. Mesa culls it as a back
    // face, and so does minigl.
    let draw = |cull: u32| {
        lit(&render(|gl| {
            gl.matrix_mode(gl::PROJECTION);
            gl.load_identity();
            gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
            gl.matrix_mode(gl::MODELVIEW);
            gl.enable(gl::CULL_FACE);
            gl.cull_face(cull);
            gl.begin(gl::TRIANGLES);
            gl.vertex4f(-1.0, -1.0, -2.0, 1.0);
            gl.vertex4f(1.0, -1.0, -2.0, 1.0);
            gl.vertex4f(0.0, 0.3, 3.0, 1.0);
            gl.end();
        }))
    };
    assert_eq!(draw(gl::BACK), 0);
    assert!(draw(gl::FRONT) > 50);
}

#[test]
fn line_mode_outlines_boundary_edges_only() {
    let quad = |gl: &mut Gl, hide_right: bool| {
        gl.begin(gl::QUADS);
        gl.vertex4f(4.3, 4.3, 0.0, 1.0);
        gl.edge_flag(if hide_right { gl::FALSE } else { gl::TRUE });
        gl.vertex4f(24.3, 4.3, 0.0, 1.0);
        gl.edge_flag(gl::TRUE);
        gl.vertex4f(24.3, 24.3, 0.0, 1.0);
        gl.vertex4f(4.3, 24.3, 0.0, 1.0);
        gl.end();
    };
    let px = render(|gl| {
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        quad(gl, false)
    });
    // Four edges of 20 pixels; nothing inside, not even the diagonal.
    assert_eq!(lit(&px), 80);
    assert!((5..24).all(|i| at(&px, i, i) == [0; 4] && at(&px, i, 28 - i) == [0; 4]));
    assert_ne!(at(&px, 24, 14), [0; 4]);
    let px = render(|gl| {
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        quad(gl, true)
    });
    assert_eq!(lit(&px), 60);
    assert_eq!(at(&px, 24, 14), [0; 4]);
    // A polygon's fan diagonals are not outlined either.
    let px = render(|gl| {
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        gl.begin(gl::POLYGON);
        for (x, y) in [(4.3, 4.3), (24.3, 4.3), (28.3, 14.3), (24.3, 24.3), (4.3, 24.3)] {
            gl.vertex4f(x, y, 0.0, 1.0);
        }
        gl.end();
    });
    assert!((6..23).all(|x| (6..23).all(|y| at(&px, x, y) == [0; 4])));
    // Edge flags do not apply to strips: every edge is outlined.
    let strip = render(|gl| {
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        gl.edge_flag(gl::FALSE);
        gl.begin(gl::TRIANGLE_STRIP);
        for (x, y) in [(4.3, 4.3), (4.3, 24.3), (24.3, 4.3), (24.3, 24.3)] {
            gl.vertex4f(x, y, 0.0, 1.0);
        }
        gl.end();
    });
    assert!(lit(&strip) > 80);
}

#[test]
fn point_mode_draws_the_vertices_that_start_boundary_edges() {
    let px = render(|gl| {
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::POINT);
        gl.begin(gl::POLYGON);
        for (i, (x, y)) in
            [(4.5, 4.5), (24.5, 4.5), (28.5, 14.5), (24.5, 24.5), (4.5, 24.5)].iter().enumerate()
        {
            gl.edge_flag(if i == 2 { gl::FALSE } else { gl::TRUE });
            gl.vertex4f(*x, *y, 0.0, 1.0);
        }
        gl.end();
    });
    let mut points: Vec<_> =
        (0..SIZE * SIZE).filter(|&i| px[i] != [0; 4]).map(|i| (i % SIZE, i / SIZE)).collect();
    points.sort();
    assert_eq!(points, vec![(4, 4), (4, 24), (24, 4), (24, 24)]);
}

#[test]
fn each_face_takes_its_own_mode() {
    let front_line_back_fill = |draw: fn(&mut Gl)| {
        lit(&render(|gl| {
            gl.polygon_mode(gl::FRONT, gl::LINE);
            gl.polygon_mode(gl::BACK, gl::FILL);
            draw(gl)
        }))
    };
    let (outline, filled) = (front_line_back_fill(ccw_triangle), front_line_back_fill(cw_triangle));
    assert!(outline < 100 && filled > 250, "{outline} {filled}");
}

#[test]
fn quads_take_mesas_pipeline_split_when_a_face_is_unfilled() {
    // A quad whose colours are not planar: the split decides the colour near corner 3.
    let quad = |gl: &mut Gl| {
        gl.begin(gl::QUADS);
        gl.color4f(1.0, 0.0, 0.0, 1.0);
        gl.vertex4f(2.3, 2.3, 0.0, 1.0);
        gl.color4f(0.0, 1.0, 0.0, 1.0);
        gl.vertex4f(28.3, 2.3, 0.0, 1.0);
        gl.color4f(1.0, 0.0, 0.0, 1.0);
        gl.vertex4f(28.3, 28.3, 0.0, 1.0);
        gl.color4f(0.0, 0.0, 1.0, 1.0);
        gl.vertex4f(2.3, 28.3, 0.0, 1.0);
        gl.end();
    };
    // Fan (0, 1, 2), (0, 2, 3): no green near corner 3.
    assert_eq!(at(&render(quad), 4, 25)[1], 0);
    // Diagonal 1–3 (Mesa's draw pipeline, which back faces in LINE mode bring in): green.
    let split = render(|gl| {
        gl.polygon_mode(gl::BACK, gl::LINE);
        quad(gl)
    });
    assert!(at(&split, 4, 25)[1] > 0);
}

#[test]
fn stipple_masks_filled_polygons_at_window_positions() {
    // Rows alternate 0xAA (bits 1, 3, 5, 7 of each byte, MSB first: odd columns empty)
    // and 0x00.
    let mut pattern = [0u8; 128];
    for row in (0..32).step_by(2) {
        pattern[row * 4..row * 4 + 4].fill(0xAA);
    }
    let px = render(|gl| {
        gl.polygon_stipple(&pattern);
        gl.enable(gl::POLYGON_STIPPLE);
        gl.rectf(0.0, 0.0, SIZE as f32, SIZE as f32);
    });
    for y in 0..SIZE {
        for x in 0..SIZE {
            assert_eq!(at(&px, x, y) != [0; 4], y % 2 == 0 && x % 2 == 0, "({x}, {y})");
        }
    }
    // LINE mode polygons are not stippled.
    let px = render(|gl| {
        gl.polygon_stipple(&[0; 128]);
        gl.enable(gl::POLYGON_STIPPLE);
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        ccw_triangle(gl);
    });
    assert!(lit(&px) > 50);
}

#[test]
fn stipple_round_trips_through_the_pixel_store_modes_and_buffers() {
    with_gl(|gl| {
        // Unpack with LSB first, rows of 40 pixels (5 bytes, alignment 1), 1 row skipped.
        gl.pixel_storei(gl::UNPACK_LSB_FIRST, 1);
        gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
        gl.pixel_storei(gl::UNPACK_ROW_LENGTH, 40);
        gl.pixel_storei(gl::UNPACK_SKIP_ROWS, 1);
        let mut source = vec![0u8; 33 * 5];
        source[5] = 0x01; // (0, 0)
        source[5 + 5 + 3] = 0x80; // (31, 1)
        gl.polygon_stipple(&source);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // Default pack modes: MSB first, 4 bytes a row.
        let mut out = [0u8; 128];
        gl.get_polygon_stipple(&mut out);
        let mut expected = [0u8; 128];
        expected[0] = 0x80;
        expected[7] = 0x01;
        assert_eq!(out, expected);

        // Through pixel buffer objects.
        let mut names = [0];
        gl.gen_buffers(1, &mut names);
        gl.bind_buffer(gl::PIXEL_PACK_BUFFER, names[0]);
        gl.buffer_data(gl::PIXEL_PACK_BUFFER, 200, None, gl::STREAM_READ);
        gl.get_polygon_stipple_to_pack_buffer(16);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        let mut read = [0u8; 128];
        gl.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 16, 128, &mut read);
        assert_eq!(read, expected);
        gl.get_polygon_stipple_to_pack_buffer(100); // passes the end
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        gl.bind_buffer(gl::PIXEL_PACK_BUFFER, 0);

        gl.pixel_storei(gl::UNPACK_LSB_FIRST, 0);
        gl.pixel_storei(gl::UNPACK_ALIGNMENT, 4);
        gl.pixel_storei(gl::UNPACK_ROW_LENGTH, 0);
        gl.pixel_storei(gl::UNPACK_SKIP_ROWS, 0);
        gl.bind_buffer(gl::PIXEL_UNPACK_BUFFER, names[0]);
        let mut data = vec![0u8; 136];
        data[8 + 127] = 0x01; // (31, 31) at offset 8
        gl.buffer_data(gl::PIXEL_UNPACK_BUFFER, 136, Some(&data), gl::STATIC_DRAW);
        gl.polygon_stipple_from_unpack_buffer(8);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.polygon_stipple_from_unpack_buffer(9);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        gl.bind_buffer(gl::PIXEL_UNPACK_BUFFER, 0);
        gl.get_polygon_stipple(&mut out);
        let mut expected = [0u8; 128];
        expected[127] = 0x01;
        assert_eq!(out, expected);
    })
}

/// The 24-bit depth stored at (x, y).
fn depth_at(gl: &mut Gl, x: i32, y: i32) -> u32 {
    let mut bytes = [0u8; 4];
    gl.read_pixels(x, y, 1, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, &mut bytes);
    u32::from_ne_bytes(bytes) >> 8
}

#[test]
fn offset_moves_depth_by_factor_times_slope_plus_units_times_r() {
    with_gl(|gl| {
        pixel_ortho(gl);
        gl.enable(gl::DEPTH_TEST);
        gl.depth_func(gl::ALWAYS);
        let draw = |gl: &mut Gl, z_right: f32| {
            gl.clear(gl::DEPTH_BUFFER_BIT);
            gl.begin(gl::TRIANGLES);
            gl.vertex4f(0.0, 0.0, 0.0, 1.0);
            gl.vertex4f(32.0, 0.0, z_right, 1.0);
            gl.vertex4f(0.0, 32.0, 0.0, 1.0);
            gl.end();
        };
        draw(gl, 0.0);
        assert_eq!(depth_at(gl, 2, 2), 8388608); // window depth 0.5, rounded
        gl.enable(gl::POLYGON_OFFSET_FILL);
        // r = 2 / (2^24 - 1) as Mesa has it: 1000 units are 2000 steps (these are the
        // values OSMesa's llvmpipe stores, rounding included).
        gl.polygon_offset(0.0, 1000.0);
        draw(gl, 0.0);
        assert_eq!(depth_at(gl, 2, 2), 8390607);
        gl.polygon_offset(0.0, 1.0);
        draw(gl, 0.0);
        assert_eq!(depth_at(gl, 2, 2), 8388609);
        // z = 0.5 at the right: window depth falls by 1/128 a pixel; factor 1 adds that.
        gl.polygon_offset(0.0, 0.0);
        draw(gl, 0.5);
        let sloped = depth_at(gl, 2, 2);
        gl.polygon_offset(1.0, 0.0);
        draw(gl, 0.5);
        assert_eq!(depth_at(gl, 2, 2) - sloped, 131072); // 2^24 / 128
        gl.polygon_offset(-2.0, -3.0);
        draw(gl, 0.5);
        assert_eq!(sloped - depth_at(gl, 2, 2), 2 * 131072 + 6);
        // Only the enable of the polygon's mode counts: LINE and POINT offsets leave
        // filled polygons alone (llvmpipe offsets them too; softpipe and the spec not).
        gl.disable(gl::POLYGON_OFFSET_FILL);
        gl.enable(gl::POLYGON_OFFSET_LINE);
        gl.enable(gl::POLYGON_OFFSET_POINT);
        gl.polygon_offset(0.0, 1000.0);
        draw(gl, 0.0);
        assert_eq!(depth_at(gl, 2, 2), 8388608);
        // In LINE mode the outline is offset (and nothing inside is drawn).
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        draw(gl, 0.0);
        let mut all = vec![0u8; SIZE * SIZE * 4];
        gl.read_pixels(0, 0, SIZE as i32, SIZE as i32, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, &mut all);
        let written: Vec<u32> = all
            .chunks(4)
            .map(|b| u32::from_ne_bytes(b.try_into().unwrap()) >> 8)
            .filter(|&d| d != 0xFF_FFFF)
            .collect();
        assert!(written.len() > 20 && written.iter().all(|&d| d == 8390607), "{written:?}");
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}
