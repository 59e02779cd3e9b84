//! The core state machine: enables, queries and their type conversions, hints, strings,
//! the attribute stacks, viewport / depth range / scissor, and the error rules (first
//! error wins; a command that errors changes nothing).

use minigl::gl;
use minigl::{Context, Gl};

/// One GL command applied to a state machine, for tables of error cases.
type GlCall = dyn Fn(&mut Gl);

fn with_gl<R>(f: impl FnOnce(&mut Gl) -> R) -> R {
    let ctx = Context::builder(32, 16).depth_stencil(24, 8).build().unwrap();
    ctx.with(f).unwrap()
}

fn ints<const N: usize>(gl: &mut Gl, pname: u32) -> [i32; N] {
    let mut v = [0; N];
    gl.get_integerv(pname, &mut v);
    v
}

#[test]
fn initial_state_is_the_specs() {
    with_gl(|gl| {
        assert_eq!(ints::<4>(gl, gl::VIEWPORT), [0, 0, 32, 16]);
        assert_eq!(ints::<4>(gl, gl::SCISSOR_BOX), [0, 0, 32, 16]);
        let mut range = [9.0; 2];
        gl.get_doublev(gl::DEPTH_RANGE, &mut range);
        assert_eq!(range, [0.0, 1.0]);
        assert_eq!(gl.is_enabled(gl::DITHER), gl::TRUE);
        assert_eq!(gl.is_enabled(gl::MULTISAMPLE), gl::TRUE);
        assert_eq!(gl.is_enabled(gl::DEPTH_TEST), gl::FALSE);
        assert_eq!(gl.get_integer(gl::PACK_ALIGNMENT), 4);
        assert_eq!(gl.get_integer(gl::UNPACK_ALIGNMENT), 4);
        assert_eq!(gl.get_integer(gl::STENCIL_WRITEMASK), -1);
        assert_eq!(gl.get_integer(gl::DEPTH_BITS), 24);
        assert_eq!(gl.get_integer(gl::STENCIL_BITS), 8);
        assert_eq!(gl.get_integer(gl::RED_BITS), 8);
        assert_eq!(gl.get_integer(gl::DOUBLEBUFFER), 0);
        assert_eq!(gl.get_integer(gl::PERSPECTIVE_CORRECTION_HINT), gl::DONT_CARE as i32);
        let mut wm = [0u8; 4];
        gl.get_booleanv(gl::COLOR_WRITEMASK, &mut wm);
        assert_eq!(wm, [1; 4]);
        let mut d = [0.0f32];
        gl.get_floatv(gl::DEPTH_CLEAR_VALUE, &mut d);
        assert_eq!(d, [1.0]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn every_enable_round_trips_and_unknown_caps_are_invalid_enum() {
    with_gl(|gl| {
        let caps = [
            gl::ALPHA_TEST,
            gl::BLEND,
            gl::CLIP_PLANE0,
            gl::CLIP_PLANE5,
            gl::COLOR_LOGIC_OP,
            gl::COLOR_MATERIAL,
            gl::COLOR_SUM,
            gl::CULL_FACE,
            gl::DEPTH_TEST,
            gl::FOG,
            gl::LIGHT0,
            gl::LIGHT7,
            gl::LIGHTING,
            gl::LINE_SMOOTH,
            gl::LINE_STIPPLE,
            gl::MAP1_VERTEX_3,
            gl::MAP2_NORMAL,
            gl::NORMALIZE,
            gl::POINT_SMOOTH,
            gl::POINT_SPRITE,
            gl::POLYGON_OFFSET_FILL,
            gl::POLYGON_OFFSET_LINE,
            gl::POLYGON_OFFSET_POINT,
            gl::POLYGON_SMOOTH,
            gl::POLYGON_STIPPLE,
            gl::RESCALE_NORMAL,
            gl::SAMPLE_ALPHA_TO_COVERAGE,
            gl::SCISSOR_TEST,
            gl::STENCIL_TEST,
            gl::TEXTURE_1D,
            gl::TEXTURE_2D,
            gl::TEXTURE_3D,
            gl::TEXTURE_CUBE_MAP,
            gl::TEXTURE_GEN_S,
            gl::TEXTURE_GEN_Q,
            gl::VERTEX_PROGRAM_POINT_SIZE,
            gl::AUTO_NORMAL,
        ];
        for &cap in &caps {
            gl.enable(cap);
            assert_eq!(gl.is_enabled(cap), gl::TRUE, "cap 0x{cap:X}");
            let mut b = [0u8];
            gl.get_booleanv(cap, &mut b);
            assert_eq!(b, [1]);
            gl.disable(cap);
            assert_eq!(gl.is_enabled(cap), gl::FALSE, "cap 0x{cap:X}");
        }
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        for bad in [gl::TRIANGLES + 0x1234, gl::HISTOGRAM, gl::COLOR_TABLE] {
            let before = gl.framebuffer_config();
            gl.enable(bad);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM, "cap 0x{bad:X}");
            assert_eq!(gl.is_enabled(bad), gl::FALSE);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM);
            assert_eq!(gl.framebuffer_config(), before);
        }
        // Client-state arrays are glEnableClientState's (GL 2.1 §2.8), not glEnable's;
        // glIsEnabled reports them (§6.1.1).
        gl.enable(gl::VERTEX_ARRAY);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        assert_eq!(gl.is_enabled(gl::VERTEX_ARRAY), gl::FALSE);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn getters_convert_between_types_as_section_6_1_2_says() {
    with_gl(|gl| {
        gl.clear_color(1.0, 0.5, 0.0, 0.25);
        let mut i = [0; 4];
        gl.get_integerv(gl::COLOR_CLEAR_VALUE, &mut i);
        assert_eq!(i, [i32::MAX, 1073741823, 0, 536870911]);
        let mut b = [9u8; 4];
        gl.get_booleanv(gl::COLOR_CLEAR_VALUE, &mut b);
        assert_eq!(b, [1, 1, 0, 1]);
        gl.viewport(1, 2, 3, 4);
        let mut f = [0.0f32; 4];
        gl.get_floatv(gl::VIEWPORT, &mut f);
        assert_eq!(f, [1.0, 2.0, 3.0, 4.0]);
        let mut d = [0.0f64; 4];
        gl.get_doublev(gl::VIEWPORT, &mut d);
        assert_eq!(d, [1.0, 2.0, 3.0, 4.0]);
        gl.get_booleanv(gl::DRAW_BUFFER, &mut b[..1]);
        assert_eq!(b[0], 1);
        // Clear values are clamped when specified.
        gl.clear_color(2.0, -1.0, 0.5, 1.0);
        gl.get_floatv(gl::COLOR_CLEAR_VALUE, &mut f);
        assert_eq!(f, [1.0, 0.0, 0.5, 1.0]);
        gl.clear_depth(7.0);
        gl.get_doublev(gl::DEPTH_CLEAR_VALUE, &mut d[..1]);
        assert_eq!(d[0], 1.0);
        gl.get_integerv(0xFFFF, &mut i);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
    })
}

#[test]
fn errors_leave_state_unchanged_and_the_first_one_sticks() {
    with_gl(|gl| {
        gl.viewport(1, 1, 10, 10);
        gl.viewport(0, 0, -1, 5);
        gl.scissor(2, 2, 4, 4);
        gl.scissor(0, 0, 4, -4);
        gl.hint(gl::FOG_HINT, gl::NICEST);
        gl.hint(gl::FOG_HINT, 0x1234); // bad mode
        gl.hint(0x1234, gl::NICEST); // bad target
        gl.stencil_mask_separate(gl::LEFT, 0);
        gl.clear(0x1);
        gl.pixel_storei(gl::PACK_ALIGNMENT, 3);
        gl.pixel_storei(gl::UNPACK_ROW_LENGTH, -1);
        gl.draw_buffer(gl::AUX0);
        gl.read_buffer(gl::FRONT_AND_BACK);
        assert_eq!(gl.pending_error().unwrap().call(), "glViewport");
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(ints::<4>(gl, gl::VIEWPORT), [1, 1, 10, 10]);
        assert_eq!(ints::<4>(gl, gl::SCISSOR_BOX), [2, 2, 4, 4]);
        assert_eq!(gl.get_integer(gl::FOG_HINT), gl::NICEST as i32);
        assert_eq!(gl.get_integer(gl::STENCIL_WRITEMASK), -1);
        assert_eq!(gl.get_integer(gl::PACK_ALIGNMENT), 4);
        assert_eq!(gl.get_integer(gl::UNPACK_ROW_LENGTH), 0);
        assert_eq!(gl.get_integer(gl::DRAW_BUFFER), gl::FRONT as i32);
        assert_eq!(gl.get_integer(gl::READ_BUFFER), gl::FRONT as i32);
        // Each error on its own gives its own code.
        let cases: [(&GlCall, u32); 6] = [
            (&|gl| gl.hint(0x1234, gl::NICEST), gl::INVALID_ENUM),
            (&|gl| gl.clear(0x1), gl::INVALID_VALUE),
            (&|gl| gl.pixel_storei(gl::PACK_ALIGNMENT, 3), gl::INVALID_VALUE),
            (&|gl| gl.draw_buffer(gl::AUX0), gl::INVALID_OPERATION),
            (&|gl| gl.read_buffer(gl::FRONT_AND_BACK), gl::INVALID_ENUM),
            (&|gl| gl.pop_attrib(), gl::STACK_UNDERFLOW),
        ];
        for (call, code) in cases {
            call(gl);
            assert_eq!(gl.get_error(), code);
        }
    })
}

#[test]
fn viewport_size_is_clamped_and_depth_range_clamped() {
    with_gl(|gl| {
        gl.viewport(-5, -6, 100_000, 20);
        let mut max = [0; 2];
        gl.get_integerv(gl::MAX_VIEWPORT_DIMS, &mut max);
        assert_eq!(ints::<4>(gl, gl::VIEWPORT), [-5, -6, max[0], 20]);
        gl.depth_range(-1.0, 0.25);
        let mut r = [0.0; 2];
        gl.get_doublev(gl::DEPTH_RANGE, &mut r);
        assert_eq!(r, [0.0, 0.25]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn strings_name_minigl() {
    with_gl(|gl| {
        let version = gl.get_string(gl::VERSION).unwrap();
        assert!(version.contains(" minigl ") && version.ends_with('\0'), "{version}");
        assert!(version.contains(env!("CARGO_PKG_VERSION")));
        assert!(gl.get_string(gl::VENDOR).unwrap().starts_with("minigl"));
        assert!(gl.get_string(gl::RENDERER).is_some());
        // Space-separated GL_ names, the working ones only: the texture ones whose
        // sampling exists, not anisotropic filtering (stored, not applied) nor 3D
        // textures by their EXT names (glTexImage3DEXT is not exported).
        let extensions = gl.get_string(gl::EXTENSIONS).unwrap();
        let names: Vec<&str> = extensions.trim_end_matches('\0').split(' ').collect();
        assert!(names.iter().all(|n| n.starts_with("GL_") && n.len() > 6), "{extensions:?}");
        assert!(names.contains(&"GL_ARB_vertex_buffer_object") && names.contains(&"GL_EXT_bgra"));
        assert!(names.contains(&"GL_ARB_multitexture") && names.contains(&"GL_ARB_texture_env_combine"));
        assert!(
            !names.iter().any(|n| n.contains("anisotropic") || n.contains("texture3D")),
            "{extensions:?}"
        );
        let mut sorted = names.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted, names, "sorted, each once");
        assert_eq!(gl.get_string(gl::TRIANGLES), None);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
    })
}

#[test]
fn push_and_pop_attrib_restore_exactly_the_named_groups() {
    with_gl(|gl| {
        gl.enable(gl::BLEND);
        gl.enable(gl::SCISSOR_TEST);
        gl.clear_color(0.25, 0.5, 0.75, 1.0);
        gl.viewport(1, 2, 3, 4);
        gl.push_attrib(gl::COLOR_BUFFER_BIT | gl::VIEWPORT_BIT);
        assert_eq!(gl.get_integer(gl::ATTRIB_STACK_DEPTH), 1);
        gl.disable(gl::BLEND);
        gl.disable(gl::SCISSOR_TEST);
        gl.clear_color(0.0, 0.0, 0.0, 0.0);
        gl.viewport(0, 0, 1, 1);
        gl.scissor(5, 5, 5, 5);
        gl.pop_attrib();
        // Colour-buffer group: blend enable and clear colour back; scissor enable is in
        // the scissor and enable groups, which were not pushed.
        assert_eq!(gl.is_enabled(gl::BLEND), gl::TRUE);
        assert_eq!(gl.is_enabled(gl::SCISSOR_TEST), gl::FALSE);
        let mut c = [0.0f32; 4];
        gl.get_floatv(gl::COLOR_CLEAR_VALUE, &mut c);
        assert_eq!(c, [0.25, 0.5, 0.75, 1.0]);
        assert_eq!(ints::<4>(gl, gl::VIEWPORT), [1, 2, 3, 4]);
        assert_eq!(ints::<4>(gl, gl::SCISSOR_BOX), [5, 5, 5, 5]);
        // GL_ENABLE_BIT restores every enable, texture-unit enables included.
        gl.push_attrib(gl::ENABLE_BIT);
        gl.enable(gl::TEXTURE_2D);
        gl.enable(gl::DEPTH_TEST);
        gl.disable(gl::DITHER);
        gl.pop_attrib();
        assert_eq!(gl.is_enabled(gl::TEXTURE_2D), gl::FALSE);
        assert_eq!(gl.is_enabled(gl::DEPTH_TEST), gl::FALSE);
        assert_eq!(gl.is_enabled(gl::DITHER), gl::TRUE);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn fog_bit_restores_the_color_sum_enable() {
    // GL 2.1 §6.2, the "Coloring" state table: COLOR_SUM's attribute is fog/enable.
    with_gl(|gl| {
        gl.enable(gl::COLOR_SUM);
        gl.enable(gl::FOG);
        gl.push_attrib(gl::FOG_BIT);
        gl.disable(gl::COLOR_SUM);
        gl.disable(gl::FOG);
        gl.pop_attrib();
        assert_eq!(gl.is_enabled(gl::COLOR_SUM), gl::TRUE);
        assert_eq!(gl.is_enabled(gl::FOG), gl::TRUE);
        // Groups without it leave it alone.
        gl.push_attrib(gl::LIGHTING_BIT | gl::COLOR_BUFFER_BIT);
        gl.disable(gl::COLOR_SUM);
        gl.pop_attrib();
        assert_eq!(gl.is_enabled(gl::COLOR_SUM), gl::FALSE);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn draw_and_read_buffer_queries_return_the_name_given() {
    // GL 2.1 §4.2.1, §4.3.2, table 6.21: DRAW_BUFFER and READ_BUFFER hold the enum set,
    // not the buffers it resolves to.
    with_gl(|gl| {
        for mode in [gl::FRONT_LEFT, gl::LEFT, gl::FRONT_AND_BACK, gl::NONE, gl::FRONT] {
            gl.draw_buffer(gl::FRONT);
            gl.clear_color(0.0, 0.0, 0.0, 0.0);
            gl.clear(gl::COLOR_BUFFER_BIT);
            gl.draw_buffer(mode);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(gl.get_integer(gl::DRAW_BUFFER), mode as i32);
            // Every name but NONE draws into the single (front left) buffer.
            gl.clear_color(1.0, 0.0, 0.0, 1.0);
            gl.clear(gl::COLOR_BUFFER_BIT);
            let written = gl.framebuffer().front[0] == [255, 0, 0, 255];
            assert_eq!(written, mode != gl::NONE, "{mode:#x}");
        }
        for mode in [gl::FRONT_LEFT, gl::LEFT, gl::FRONT] {
            gl.read_buffer(mode);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(gl.get_integer(gl::READ_BUFFER), mode as i32);
        }
    });
    // Double buffered: LEFT and FRONT_AND_BACK draw both buffers, BACK_LEFT the back.
    let ctx = Context::builder(2, 2).double_buffered(true).build().unwrap();
    ctx.with(|gl| {
        for (mode, front, back) in
            [(gl::LEFT, true, true), (gl::BACK_LEFT, false, true), (gl::FRONT_LEFT, true, false)]
        {
            gl.draw_buffer(gl::FRONT_AND_BACK);
            gl.clear_color(0.0, 0.0, 0.0, 0.0);
            gl.clear(gl::COLOR_BUFFER_BIT);
            gl.draw_buffer(mode);
            assert_eq!(gl.get_integer(gl::DRAW_BUFFER), mode as i32);
            gl.clear_color(0.0, 1.0, 0.0, 1.0);
            gl.clear(gl::COLOR_BUFFER_BIT);
            let fb = gl.framebuffer();
            assert_eq!(fb.front[0] == [0, 255, 0, 255], front, "{mode:#x}");
            assert_eq!(fb.back.as_ref().unwrap()[0] == [0, 255, 0, 255], back, "{mode:#x}");
        }
        gl.read_buffer(gl::BACK_LEFT);
        assert_eq!(gl.get_integer(gl::READ_BUFFER), gl::BACK_LEFT as i32);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
    .unwrap();
}

#[test]
fn attrib_stacks_overflow_and_underflow() {
    with_gl(|gl| {
        let max = gl.get_integer(gl::MAX_ATTRIB_STACK_DEPTH);
        assert!(max >= 16);
        for _ in 0..max {
            gl.push_attrib(gl::ALL_ATTRIB_BITS);
        }
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.push_attrib(gl::ALL_ATTRIB_BITS);
        assert_eq!(gl.get_error(), gl::STACK_OVERFLOW);
        assert_eq!(gl.get_integer(gl::ATTRIB_STACK_DEPTH), max);
        for _ in 0..max {
            gl.pop_attrib();
        }
        gl.pop_attrib();
        assert_eq!(gl.get_error(), gl::STACK_UNDERFLOW);

        let cmax = gl.get_integer(gl::MAX_CLIENT_ATTRIB_STACK_DEPTH);
        gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
        gl.push_client_attrib(gl::CLIENT_ALL_ATTRIB_BITS);
        gl.pixel_storei(gl::PACK_ALIGNMENT, 8);
        gl.pixel_storei(gl::UNPACK_SKIP_ROWS, 3);
        gl.pop_client_attrib();
        assert_eq!(gl.get_integer(gl::PACK_ALIGNMENT), 1);
        assert_eq!(gl.get_integer(gl::UNPACK_SKIP_ROWS), 0);
        for _ in 0..cmax {
            gl.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
        }
        gl.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
        assert_eq!(gl.get_error(), gl::STACK_OVERFLOW);
        assert_eq!(gl.get_integer(gl::CLIENT_ATTRIB_STACK_DEPTH), cmax);
        for _ in 0..=cmax {
            gl.pop_client_attrib();
        }
        assert_eq!(gl.get_error(), gl::STACK_UNDERFLOW);
    })
}

#[test]
fn clear_honours_scissor_and_every_mask() {
    let ctx = Context::builder(8, 8).depth_stencil(16, 8).build().unwrap();
    ctx.with(|gl| {
        gl.clear_color(0.0, 0.0, 0.0, 0.0);
        gl.clear_depth(1.0);
        gl.clear_stencil(0);
        gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        gl.enable(gl::SCISSOR_TEST);
        gl.scissor(2, 3, 3, 2);
        gl.color_mask(gl::TRUE, gl::FALSE, gl::TRUE, gl::FALSE);
        gl.clear_color(1.0, 1.0, 1.0, 1.0);
        gl.depth_mask(gl::FALSE);
        gl.clear_depth(0.0);
        gl.stencil_mask(0x0F);
        gl.clear_stencil(0xFF);
        gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        let fb = gl.framebuffer();
        let at = |x: usize, y: usize| y * 8 + x;
        assert_eq!(fb.front[at(2, 3)], [255, 0, 255, 0]);
        assert_eq!(fb.front[at(4, 4)], [255, 0, 255, 0]);
        assert_eq!(fb.front[at(5, 4)], [0; 4]);
        assert_eq!(fb.front[at(2, 5)], [0; 4]);
        assert_eq!(fb.front[at(1, 3)], [0; 4]);
        // Depth writes masked off: still the first clear's 1.0.
        assert_eq!(fb.depth_stencil.as_ref().unwrap().depths()[at(3, 3)], 0xFFFF);
        assert_eq!(fb.depth_stencil.as_ref().unwrap().stencils()[at(3, 3)], 0x0F);
        assert_eq!(fb.depth_stencil.as_ref().unwrap().stencils()[at(0, 0)], 0);
    })
    .unwrap();
}

#[test]
fn scissor_box_outside_the_window_clears_nothing() {
    let ctx = Context::builder(8, 8).build().unwrap();
    ctx.with(|gl| {
        gl.enable(gl::SCISSOR_TEST);
        gl.scissor(-20, 2, 10, 100);
        gl.clear_color(1.0, 1.0, 1.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
        gl.scissor(6, 6, 1000, 1000);
        gl.clear(gl::COLOR_BUFFER_BIT);
        let fb = gl.framebuffer();
        let lit = fb.front.iter().filter(|p| **p == [255; 4]).count();
        assert_eq!(lit, 4);
        assert_eq!(fb.front[7 * 8 + 7], [255; 4]);
    })
    .unwrap();
}
