//! The per-fragment operations (GL 2.1 §4.1) through the Gl methods: alpha, stencil and
//! depth tests with every function, the stencil operations on both faces, blending
//! (factors, equations, constant colour), the logic op, their interplay with the write
//! masks and `glClear`, their state queries, attribute groups and errors.

use minigl::gl;
use minigl::{Context, Gl};

const SIZE: usize = 16;

/// One GL command applied to a state machine, for tables of error cases.
type GlCall = dyn Fn(&mut Gl);

fn with_gl<R>(f: impl FnOnce(&mut Gl) -> R) -> R {
    with_buffers(24, 8, f)
}

fn with_buffers<R>(depth_bits: u8, stencil_bits: u8, f: impl FnOnce(&mut Gl) -> R) -> R {
    let ctx = Context::builder(SIZE, SIZE).depth_stencil(depth_bits, stencil_bits).build().unwrap();
    ctx.with(|gl| {
        // Window coordinates = object coordinates; window z = (1 − z) / 2.
        gl.matrix_mode(gl::PROJECTION);
        gl.load_identity();
        gl.ortho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
        gl.matrix_mode(gl::MODELVIEW);
        gl.load_identity();
        f(gl)
    })
    .unwrap()
}

/// A rectangle at object depth z (window depth (1 − z) / 2), counter-clockwise.
fn rect(gl: &mut Gl, x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    gl.begin(gl::TRIANGLES);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)] {
        gl.vertex4f(x, y, z, 1.0);
    }
    gl.end();
}

/// The same rectangle wound clockwise: back-facing.
fn rect_cw(gl: &mut Gl, x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    gl.begin(gl::TRIANGLES);
    for (x, y) in [(x0, y0), (x1, y1), (x1, y0), (x0, y0), (x0, y1), (x1, y1)] {
        gl.vertex4f(x, y, z, 1.0);
    }
    gl.end();
}

fn full(gl: &mut Gl, z: f32) {
    rect(gl, 0.0, 0.0, SIZE as f32, SIZE as f32, z);
}

fn pixel(gl: &mut Gl, x: usize, y: usize) -> [u8; 4] {
    gl.framebuffer().front[y * SIZE + x]
}

fn stencil(gl: &mut Gl, x: usize, y: usize) -> u8 {
    gl.framebuffer().depth_stencil.as_ref().unwrap().stencils()[y * SIZE + x]
}

fn depth(gl: &mut Gl, x: usize, y: usize) -> u32 {
    gl.framebuffer().depth_stencil.as_ref().unwrap().depths()[y * SIZE + x]
}

fn int(gl: &mut Gl, pname: u32) -> i32 {
    gl.get_integer(pname)
}

const FUNCS: [u32; 8] =
    [gl::NEVER, gl::LESS, gl::EQUAL, gl::LEQUAL, gl::GREATER, gl::NOTEQUAL, gl::GEQUAL, gl::ALWAYS];

/// Whether `func` passes for incoming a below, equal to and above the reference.
fn expected(func: u32) -> [bool; 3] {
    match func {
        gl::NEVER => [false, false, false],
        gl::LESS => [true, false, false],
        gl::EQUAL => [false, true, false],
        gl::LEQUAL => [true, true, false],
        gl::GREATER => [false, false, true],
        gl::NOTEQUAL => [true, false, true],
        gl::GEQUAL => [false, true, true],
        _ => [true, true, true],
    }
}

#[test]
fn alpha_test_every_function_in_8_bit_fixed_point() {
    with_gl(|gl| {
        gl.enable(gl::ALPHA_TEST);
        for func in FUNCS {
            gl.clear(gl::COLOR_BUFFER_BIT);
            // Reference 0.4 = 102 in 8 bits; 0.401 rounds to 102 too: equal.
            gl.alpha_func(func, 0.4);
            for (i, a) in [0.31, 0.401, 0.5].into_iter().enumerate() {
                gl.color4f(1.0, 1.0, 1.0, a);
                rect(gl, i as f32 * 4.0, 0.0, i as f32 * 4.0 + 4.0, 4.0, 0.0);
            }
            let drawn = [0, 1, 2].map(|i| pixel(gl, i * 4 + 1, 1)[0] == 255);
            assert_eq!(drawn, expected(func), "{func:#x}");
        }
        // The reference is clamped to [0, 1] when specified.
        gl.alpha_func(gl::LESS, 2.0);
        let mut r = [0.0f32];
        gl.get_floatv(gl::ALPHA_TEST_REF, &mut r);
        assert_eq!(r, [1.0]);
        assert_eq!(int(gl, gl::ALPHA_TEST_FUNC), gl::LESS as i32);
        assert_eq!(int(gl, gl::ALPHA_TEST_REF), i32::MAX);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn depth_test_every_function_and_the_mask() {
    with_gl(|gl| {
        assert_eq!(int(gl, gl::DEPTH_FUNC), gl::LESS as i32);
        gl.enable(gl::DEPTH_TEST);
        for func in FUNCS {
            gl.clear_depth(1.0);
            gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            gl.depth_func(gl::ALWAYS);
            gl.color4f(0.0, 0.0, 1.0, 1.0);
            full(gl, 0.0); // stored depth 0.5
            gl.depth_func(func);
            gl.color4f(1.0, 0.0, 0.0, 1.0);
            // Nearer, the same geometry (equal depth), farther.
            rect(gl, 0.0, 0.0, 4.0, 4.0, 0.5);
            rect(gl, 4.0, 0.0, 8.0, 4.0, 0.0);
            rect(gl, 8.0, 0.0, 12.0, 4.0, -0.5);
            let drawn = [0, 1, 2].map(|i| pixel(gl, i * 4 + 1, 1)[0] == 255);
            assert_eq!(drawn, expected(func), "{func:#x}");
            // Where the fragment passed, the buffer holds its depth.
            let passed_near = expected(func)[0];
            let d = depth(gl, 1, 1);
            assert_eq!(d == 0x40_0000, passed_near, "{func:#x}: depth {d:#x}");
        }
        // glDepthMask(FALSE): the test still runs, nothing is written.
        gl.clear(gl::DEPTH_BUFFER_BIT);
        gl.depth_func(gl::LESS);
        gl.depth_mask(gl::FALSE);
        full(gl, 0.5);
        assert_eq!(depth(gl, 3, 3), 0xFF_FFFF);
        assert_eq!(pixel(gl, 3, 3), [255, 0, 0, 255]);
        // Depth test off: no depth writes either.
        gl.depth_mask(gl::TRUE);
        gl.disable(gl::DEPTH_TEST);
        full(gl, 0.5);
        assert_eq!(depth(gl, 3, 3), 0xFF_FFFF);
    })
}

#[test]
fn colour_masked_and_drawbuffer_none_draws_still_write_depth_and_stencil() {
    with_gl(|gl| {
        gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        gl.enable(gl::DEPTH_TEST);
        gl.enable(gl::STENCIL_TEST);
        gl.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
        gl.color_mask(gl::FALSE, gl::FALSE, gl::FALSE, gl::FALSE);
        gl.color4f(1.0, 1.0, 1.0, 1.0);
        full(gl, 0.2); // window depth 0.4: 0.4 · (2²⁴ − 1) = 0x666666
        assert_eq!((pixel(gl, 2, 2), depth(gl, 2, 2), stencil(gl, 2, 2)), ([0; 4], 0x66_6666, 1));
        gl.color_mask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);
        gl.draw_buffer(gl::NONE);
        full(gl, 0.5);
        assert_eq!((pixel(gl, 2, 2), depth(gl, 2, 2), stencil(gl, 2, 2)), ([0; 4], 0x40_0000, 2));
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn missing_depth_and_stencil_buffers_pass_their_tests() {
    with_buffers(0, 0, |gl| {
        gl.enable(gl::DEPTH_TEST);
        gl.depth_func(gl::NEVER);
        gl.enable(gl::STENCIL_TEST);
        gl.stencil_func(gl::NEVER, 0, 0xFF);
        gl.color4f(0.0, 1.0, 0.0, 1.0);
        full(gl, 0.0);
        assert_eq!(pixel(gl, 5, 5), [0, 255, 0, 255]);
        // The reference reads clamped to the (absent) buffer's range.
        gl.stencil_func(gl::NEVER, 7, 0xFF);
        assert_eq!(int(gl, gl::STENCIL_REF), 0);
    })
}

#[test]
fn stencil_test_every_function_with_masks() {
    with_gl(|gl| {
        gl.enable(gl::STENCIL_TEST);
        gl.color4f(1.0, 1.0, 1.0, 1.0);
        for func in FUNCS {
            gl.clear(gl::COLOR_BUFFER_BIT);
            // Stored values 0x13, 0x24, 0x35 in three columns; masked with 0x0F they are
            // 3, 4, 5; the reference 0xF4 masks to 4.
            for (i, v) in [0x13, 0x24, 0x35].into_iter().enumerate() {
                gl.stencil_func(gl::ALWAYS, v, 0xFF);
                gl.stencil_op(gl::REPLACE, gl::REPLACE, gl::REPLACE);
                gl.color_mask(gl::FALSE, gl::FALSE, gl::FALSE, gl::FALSE);
                rect(gl, i as f32 * 4.0, 0.0, i as f32 * 4.0 + 4.0, 4.0, 0.0);
            }
            gl.color_mask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);
            gl.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
            gl.stencil_func(func, 0xF4, 0x0F);
            rect(gl, 0.0, 0.0, 12.0, 4.0, 0.0);
            // The test is ref func stored: ref 4 vs stored 3, 4, 5 → above, equal, below.
            let drawn = [2, 1, 0].map(|i| pixel(gl, i * 4 + 1, 1)[0] == 255);
            assert_eq!(drawn, expected(func), "{func:#x}");
        }
        assert_eq!((int(gl, gl::STENCIL_REF), int(gl, gl::STENCIL_VALUE_MASK)), (0xF4, 0x0F));
    })
}

#[test]
fn stencil_ops_all_eight_on_fail_depth_fail_and_depth_pass() {
    let ops = [
        (gl::KEEP, 0x81),
        (gl::ZERO, 0x00),
        (gl::REPLACE, 0x5C),
        (gl::INCR, 0x82),
        (gl::DECR, 0x80),
        (gl::INVERT, 0x7E),
        (gl::INCR_WRAP, 0x82),
        (gl::DECR_WRAP, 0x80),
    ];
    with_gl(|gl| {
        gl.enable(gl::STENCIL_TEST);
        gl.enable(gl::DEPTH_TEST);
        for (op, result) in ops {
            for case in 0..3 {
                gl.clear_stencil(0x81);
                gl.clear_depth(0.5);
                gl.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
                let (func, z) = match case {
                    0 => (gl::NEVER, 0.5),   // stencil fails
                    1 => (gl::ALWAYS, -0.5), // depth fails (0.75 ≥ 0.5)
                    _ => (gl::ALWAYS, 0.5),  // both pass (0.25 < 0.5)
                };
                gl.stencil_func(func, 0x5C, 0xFF);
                let [a, b, c] = [gl::KEEP; 3];
                let (fail, zfail, zpass) = match case {
                    0 => (op, b, c),
                    1 => (a, op, c),
                    _ => (a, b, op),
                };
                gl.stencil_op(fail, zfail, zpass);
                full(gl, z);
                assert_eq!(stencil(gl, 4, 4), result, "op {op:#x} case {case}");
            }
        }
        // Saturation and wrapping at the ends of the 8-bit range.
        gl.disable(gl::DEPTH_TEST);
        gl.stencil_func(gl::ALWAYS, 0, 0xFF);
        for (clear, op, result) in [
            (0xFF, gl::INCR, 0xFF),
            (0xFF, gl::INCR_WRAP, 0x00),
            (0x00, gl::DECR, 0x00),
            (0x00, gl::DECR_WRAP, 0xFF),
        ] {
            gl.clear_stencil(clear);
            gl.clear(gl::STENCIL_BUFFER_BIT);
            gl.stencil_op(gl::KEEP, gl::KEEP, op);
            full(gl, 0.0);
            assert_eq!(stencil(gl, 1, 1), result, "{op:#x} on {clear:#x}");
        }
        // The write mask: only its bits change.
        gl.clear_stencil(0xAA);
        gl.clear(gl::STENCIL_BUFFER_BIT);
        gl.stencil_mask(0x0F);
        gl.stencil_op(gl::KEEP, gl::KEEP, gl::INVERT);
        full(gl, 0.0);
        assert_eq!(stencil(gl, 1, 1), 0xA5);
    })
}

#[test]
fn two_sided_stencil_chooses_the_face_by_winding() {
    with_gl(|gl| {
        gl.enable(gl::STENCIL_TEST);
        gl.stencil_func_separate(gl::FRONT, gl::ALWAYS, 0x11, 0xFF);
        gl.stencil_func_separate(gl::BACK, gl::ALWAYS, 0x22, 0xFF);
        gl.stencil_op_separate(gl::FRONT, gl::KEEP, gl::KEEP, gl::REPLACE);
        gl.stencil_op_separate(gl::BACK, gl::KEEP, gl::KEEP, gl::INCR);
        gl.stencil_mask_separate(gl::BACK, 0x0F);
        rect(gl, 0.0, 0.0, 8.0, 16.0, 0.0);
        rect_cw(gl, 8.0, 0.0, 16.0, 16.0, 0.0);
        rect_cw(gl, 8.0, 0.0, 16.0, 16.0, 0.0);
        assert_eq!((stencil(gl, 2, 2), stencil(gl, 12, 2)), (0x11, 0x02));
        // Points and lines are front-facing.
        gl.stencil_op_separate(gl::FRONT, gl::KEEP, gl::KEEP, gl::INVERT);
        gl.begin(gl::POINTS);
        gl.vertex4f(12.5, 8.5, 0.0, 1.0);
        gl.end();
        assert_eq!(stencil(gl, 12, 8), !0x02);
        assert_eq!(int(gl, gl::STENCIL_BACK_REF), 0x22);
        assert_eq!(int(gl, gl::STENCIL_BACK_PASS_DEPTH_PASS), gl::INCR as i32);
        assert_eq!(int(gl, gl::STENCIL_PASS_DEPTH_PASS), gl::INVERT as i32);
        assert_eq!(int(gl, gl::STENCIL_BACK_FUNC), gl::ALWAYS as i32);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

/// Clears to `dst` (blending and logic op do not apply to clears), draws `src` over it.
fn draw_over(gl: &mut Gl, dst: [f32; 4], src: [f32; 4]) -> [u8; 4] {
    gl.clear_color(dst[0], dst[1], dst[2], dst[3]);
    gl.clear(gl::COLOR_BUFFER_BIT);
    gl.color4f(src[0], src[1], src[2], src[3]);
    full(gl, 0.0);
    pixel(gl, 7, 7)
}

#[test]
fn blending_factors_equations_and_constant_colour() {
    with_gl(|gl| {
        let (dst, src) = ([0.2, 0.8, 1.0, 0.4], [1.0, 0.4, 0.2, 0.6]);
        gl.enable(gl::BLEND);
        gl.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        // 0.6 · src + 0.4 · dst.
        assert_eq!(draw_over(gl, dst, src), [173, 143, 133, 133]);
        gl.blend_func(gl::ONE, gl::ONE);
        assert_eq!(draw_over(gl, dst, src), [255, 255, 255, 255]);
        gl.blend_equation(gl::FUNC_SUBTRACT);
        assert_eq!(draw_over(gl, dst, src), [204, 0, 0, 51]);
        gl.blend_equation(gl::FUNC_REVERSE_SUBTRACT);
        assert_eq!(draw_over(gl, dst, src), [0, 102, 204, 0]);
        gl.blend_equation(gl::MIN);
        assert_eq!(draw_over(gl, dst, src), [51, 102, 51, 102]);
        gl.blend_equation(gl::MAX);
        assert_eq!(draw_over(gl, dst, src), [255, 204, 255, 153]);
        gl.blend_equation_separate(gl::FUNC_ADD, gl::MIN);
        gl.blend_func_separate(gl::CONSTANT_COLOR, gl::ZERO, gl::ONE, gl::ONE);
        gl.blend_color(0.2, 0.4, 2.0, -1.0); // clamped to (0.2, 0.4, 1, 0)
        assert_eq!(draw_over(gl, dst, src), [51, 41, 51, 102]);
        let mut c = [0.0f32; 4];
        gl.get_floatv(gl::BLEND_COLOR, &mut c);
        assert_eq!(c, [0.2, 0.4, 1.0, 0.0]);
        assert_eq!(int(gl, gl::BLEND_SRC), gl::CONSTANT_COLOR as i32);
        assert_eq!(int(gl, gl::BLEND_SRC_RGB), gl::CONSTANT_COLOR as i32);
        assert_eq!(int(gl, gl::BLEND_DST), gl::ZERO as i32);
        assert_eq!(int(gl, gl::BLEND_SRC_ALPHA), gl::ONE as i32);
        assert_eq!(int(gl, gl::BLEND_DST_ALPHA), gl::ONE as i32);
        assert_eq!(int(gl, gl::BLEND_EQUATION), gl::FUNC_ADD as i32);
        assert_eq!(int(gl, gl::BLEND_EQUATION_ALPHA), gl::MIN as i32);
        // SRC_ALPHA_SATURATE: min(0.6, 1 − 0.4) for colour, 1 for alpha.
        gl.blend_equation(gl::FUNC_ADD);
        gl.blend_func(gl::SRC_ALPHA_SATURATE, gl::ZERO);
        assert_eq!(draw_over(gl, dst, src), [153, 61, 31, 153]);
        // The colour mask applies to the blended result.
        gl.blend_func(gl::ONE, gl::ONE);
        gl.clear_color(dst[0], dst[1], dst[2], dst[3]);
        gl.clear(gl::COLOR_BUFFER_BIT);
        gl.color_mask(gl::TRUE, gl::FALSE, gl::TRUE, gl::FALSE);
        full(gl, 0.0);
        assert_eq!(pixel(gl, 7, 7), [255, 204, 255, 102]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn logic_op_replaces_blending_and_dither_changes_nothing() {
    with_gl(|gl| {
        assert_eq!(int(gl, gl::LOGIC_OP_MODE), gl::COPY as i32);
        gl.enable(gl::BLEND);
        gl.blend_func(gl::ONE, gl::ONE);
        gl.enable(gl::COLOR_LOGIC_OP);
        gl.logic_op(gl::XOR);
        // dst 0x33 = 0.2, src 0xFF / 0x66 / 0x33 / 0x99.
        let out = draw_over(gl, [0.2; 4], [1.0, 0.4, 0.2, 0.6]);
        assert_eq!(out, [0xCC, 0x55, 0x00, 0xAA]);
        let mut results = Vec::new();
        for op in 0x1500..=0x150F {
            gl.logic_op(op);
            results.push(draw_over(gl, [0.2; 4], [0.6; 4])[0]);
        }
        // s = 0x99, d = 0x33.
        let (s, d) = (0x99u8, 0x33u8);
        let table = [
            0,
            s & d,
            s & !d,
            s,
            !s & d,
            d,
            s ^ d,
            s | d,
            !(s | d),
            !(s ^ d),
            !d,
            s | !d,
            !s,
            !s | d,
            !(s & d),
            0xFF,
        ];
        assert_eq!(results, table);
        // Dithering is the identity (GL 2.1 §4.1.9 permits it).
        gl.disable(gl::COLOR_LOGIC_OP);
        gl.blend_func(gl::ONE, gl::ZERO);
        gl.enable(gl::DITHER);
        assert_eq!(draw_over(gl, [0.0; 4], [0.31, 0.55, 0.71, 1.0]), [79, 140, 181, 255]);
    })
}

#[test]
fn clear_ignores_the_per_fragment_tests() {
    with_gl(|gl| {
        gl.enable(gl::ALPHA_TEST);
        gl.alpha_func(gl::NEVER, 0.0);
        gl.enable(gl::STENCIL_TEST);
        gl.stencil_func(gl::NEVER, 0, 0);
        gl.enable(gl::DEPTH_TEST);
        gl.depth_func(gl::NEVER);
        gl.enable(gl::BLEND);
        gl.blend_func(gl::ZERO, gl::ONE);
        gl.enable(gl::COLOR_LOGIC_OP);
        gl.logic_op(gl::NOOP);
        gl.clear_color(0.2, 0.4, 0.6, 0.8);
        gl.clear_depth(0.25);
        gl.clear_stencil(0x3C);
        gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        assert_eq!(pixel(gl, 0, 0), [51, 102, 153, 204]);
        assert_eq!((depth(gl, 0, 0), stencil(gl, 0, 0)), (0x40_0000, 0x3C));
    })
}

#[test]
fn bad_enums_and_begin_end_change_nothing() {
    with_gl(|gl| {
        let calls: [(&str, &GlCall); 14] = [
            ("AlphaFunc", &|gl| gl.alpha_func(gl::KEEP, 0.5)),
            ("StencilFunc", &|gl| gl.stencil_func(gl::ZERO, 1, 1)),
            ("StencilFuncSeparate face", &|gl| gl.stencil_func_separate(gl::LEFT, gl::LESS, 1, 1)),
            ("StencilOp", &|gl| gl.stencil_op(gl::KEEP, gl::LESS, gl::KEEP)),
            ("StencilOpSeparate", &|gl| gl.stencil_op_separate(gl::FRONT, gl::KEEP, gl::KEEP, gl::ONE)),
            ("StencilOpSeparate face", &|gl| {
                gl.stencil_op_separate(gl::FRONT_LEFT, gl::ZERO, gl::ZERO, gl::ZERO)
            }),
            ("DepthFunc", &|gl| gl.depth_func(gl::ZERO)),
            ("BlendFunc", &|gl| gl.blend_func(gl::SRC_ALPHA, gl::LESS)),
            ("BlendFunc dst saturate", &|gl| gl.blend_func(gl::SRC_ALPHA, gl::SRC_ALPHA_SATURATE)),
            ("BlendFuncSeparate", &|gl| gl.blend_func_separate(gl::ZERO, gl::ZERO, gl::ZERO, gl::KEEP)),
            ("BlendEquation", &|gl| gl.blend_equation(gl::LOGIC_OP)),
            ("BlendEquationSeparate", &|gl| gl.blend_equation_separate(gl::MIN, gl::ONE)),
            ("LogicOp", &|gl| gl.logic_op(gl::COPY_PIXEL_TOKEN)),
            ("LogicOp zero", &|gl| gl.logic_op(0)),
        ];
        let snapshot = |gl: &mut Gl| {
            [
                gl::ALPHA_TEST_FUNC,
                gl::STENCIL_FUNC,
                gl::STENCIL_REF,
                gl::STENCIL_VALUE_MASK,
                gl::STENCIL_FAIL,
                gl::STENCIL_PASS_DEPTH_PASS,
                gl::STENCIL_BACK_FAIL,
                gl::DEPTH_FUNC,
                gl::BLEND_SRC_RGB,
                gl::BLEND_DST_RGB,
                gl::BLEND_DST_ALPHA,
                gl::BLEND_EQUATION_RGB,
                gl::BLEND_EQUATION_ALPHA,
                gl::LOGIC_OP_MODE,
            ]
            .map(|p| gl.get_integer(p))
        };
        let before = snapshot(gl);
        for (name, call) in calls {
            call(gl);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM, "{name}");
            assert_eq!(snapshot(gl), before, "{name}");
        }
        // Inside glBegin/glEnd: GL_INVALID_OPERATION and nothing changes.
        gl.begin(gl::TRIANGLES);
        gl.depth_func(gl::GREATER);
        gl.blend_color(1.0, 1.0, 1.0, 1.0);
        gl.logic_op(gl::XOR);
        gl.stencil_op(gl::ZERO, gl::ZERO, gl::ZERO);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(snapshot(gl), before);
        let mut c = [9.0f32; 4];
        gl.get_floatv(gl::BLEND_COLOR, &mut c);
        assert_eq!(c, [0.0; 4]);
    })
}

#[test]
fn attribute_groups_save_and_restore_the_state() {
    with_gl(|gl| {
        gl.push_attrib(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        gl.alpha_func(gl::GREATER, 0.5);
        gl.blend_func_separate(gl::DST_COLOR, gl::ZERO, gl::ONE, gl::ONE);
        gl.blend_equation(gl::MAX);
        gl.blend_color(1.0, 0.5, 0.25, 0.0);
        gl.logic_op(gl::NAND);
        gl.depth_func(gl::GEQUAL);
        gl.stencil_func_separate(gl::BACK, gl::EQUAL, 3, 0x0F);
        gl.stencil_op(gl::ZERO, gl::INCR_WRAP, gl::DECR_WRAP);
        assert_eq!(int(gl, gl::STENCIL_BACK_VALUE_MASK), 0x0F);
        // Only the depth group comes back: the others keep their new values.
        gl.push_attrib(gl::DEPTH_BUFFER_BIT);
        gl.depth_func(gl::NEVER);
        gl.pop_attrib();
        assert_eq!(int(gl, gl::DEPTH_FUNC), gl::GEQUAL as i32);
        gl.pop_attrib();
        assert_eq!(int(gl, gl::ALPHA_TEST_FUNC), gl::ALWAYS as i32);
        assert_eq!(int(gl, gl::BLEND_SRC_RGB), gl::ONE as i32);
        assert_eq!(int(gl, gl::BLEND_EQUATION_RGB), gl::FUNC_ADD as i32);
        assert_eq!(int(gl, gl::LOGIC_OP_MODE), gl::COPY as i32);
        assert_eq!(int(gl, gl::DEPTH_FUNC), gl::LESS as i32);
        assert_eq!(int(gl, gl::STENCIL_BACK_FUNC), gl::ALWAYS as i32);
        assert_eq!(int(gl, gl::STENCIL_BACK_VALUE_MASK), -1);
        assert_eq!(int(gl, gl::STENCIL_PASS_DEPTH_FAIL), gl::KEEP as i32);
        let mut c = [9.0f32; 4];
        gl.get_floatv(gl::BLEND_COLOR, &mut c);
        assert_eq!(c, [0.0; 4]);
        // COLOR_BUFFER_BIT leaves the stencil state alone, and the reverse.
        gl.push_attrib(gl::COLOR_BUFFER_BIT);
        gl.stencil_func(gl::LESS, 1, 1);
        gl.pop_attrib();
        assert_eq!(int(gl, gl::STENCIL_FUNC), gl::LESS as i32);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn the_c_named_layer_reaches_the_same_commands() {
    let ctx = Context::builder(4, 4).depth_stencil(24, 8).build().unwrap();
    ctx.make_current().unwrap();
    gl::AlphaFunc(gl::LEQUAL, 0.25);
    gl::StencilFunc(gl::GEQUAL, 300, 0xF0);
    gl::StencilFuncSeparate(gl::BACK, gl::NOTEQUAL, 5, 0x3);
    gl::StencilOp(gl::INCR, gl::DECR, gl::INVERT);
    gl::StencilOpSeparate(gl::BACK, gl::ZERO, gl::REPLACE, gl::INCR_WRAP);
    gl::DepthFunc(gl::GREATER);
    gl::BlendFunc(gl::ONE_MINUS_DST_ALPHA, gl::CONSTANT_ALPHA);
    gl::BlendFuncSeparate(
        gl::ONE_MINUS_CONSTANT_COLOR,
        gl::DST_ALPHA,
        gl::SRC_COLOR,
        gl::ONE_MINUS_SRC_COLOR,
    );
    gl::BlendEquation(gl::FUNC_REVERSE_SUBTRACT);
    gl::BlendEquationSeparate(gl::MIN, gl::MAX);
    gl::BlendColor(0.5, 0.25, 0.75, 1.0);
    gl::LogicOp(gl::OR_REVERSE);
    let get = |p| {
        let mut v = 0;
        unsafe { gl::GetIntegerv(p, &mut v) };
        v as u32
    };
    assert_eq!(get(gl::ALPHA_TEST_FUNC), gl::LEQUAL);
    assert_eq!(get(gl::STENCIL_REF), 255); // clamped to the 8-bit buffer
    assert_eq!(get(gl::STENCIL_VALUE_MASK), 0xF0);
    assert_eq!(get(gl::STENCIL_BACK_REF), 5);
    assert_eq!(get(gl::STENCIL_FAIL), gl::INCR);
    assert_eq!(get(gl::STENCIL_BACK_PASS_DEPTH_FAIL), gl::REPLACE);
    assert_eq!(get(gl::DEPTH_FUNC), gl::GREATER);
    assert_eq!(get(gl::BLEND_SRC), gl::ONE_MINUS_CONSTANT_COLOR);
    assert_eq!(get(gl::BLEND_DST_RGB), gl::DST_ALPHA);
    assert_eq!(get(gl::BLEND_SRC_ALPHA), gl::SRC_COLOR);
    assert_eq!(get(gl::BLEND_DST_ALPHA), gl::ONE_MINUS_SRC_COLOR);
    assert_eq!(get(gl::BLEND_EQUATION_RGB), gl::MIN);
    assert_eq!(get(gl::BLEND_EQUATION_ALPHA), gl::MAX);
    assert_eq!(get(gl::LOGIC_OP_MODE), gl::OR_REVERSE);
    assert_eq!(gl::GetError(), gl::NO_ERROR);
    Context::release_current();
}
