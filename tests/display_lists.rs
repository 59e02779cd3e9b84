//! Display lists (GL 2.1 §5.4): the state and its queries, each command's errors with
//! "nothing changed" checked after them, COMPILE against COMPILE_AND_EXECUTE, errors
//! raised at execution, the nesting limit, `glCallLists` with every type and the list
//! base, deleted lists, the share group, `GL_LIST_BIT`, the commands executed
//! immediately, and what is captured at compile time (vertex arrays, pixels).

use minigl::gl;
use minigl::{Context, Gl};

fn with_gl<R>(f: impl FnOnce(&mut Gl) -> R) -> R {
    Context::builder(8, 8).build().unwrap().with(f).unwrap()
}

fn int(gl: &mut Gl, pname: u32) -> i32 {
    gl.get_integer(pname)
}

fn pixel(gl: &mut Gl, x: i32, y: i32) -> [u8; 4] {
    let mut p = [0u8; 4];
    gl.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut p);
    p
}

fn clear(gl: &mut Gl) {
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.clear(gl::COLOR_BUFFER_BIT);
}

/// The x translation of the modelview matrix: lists below translate by their own name
/// so that the sum tells which ones ran.
fn translation_x(gl: &mut Gl) -> f32 {
    let mut m = [0f32; 16];
    gl.get_floatv(gl::MODELVIEW_MATRIX, &mut m);
    m[12]
}

fn current_color(gl: &mut Gl) -> [f32; 4] {
    let mut c = [0f32; 4];
    gl.get_floatv(gl::CURRENT_COLOR, &mut c);
    c
}

/// A quad over the whole window in `color`, with Begin/End.
fn quad(gl: &mut Gl, color: [f32; 3]) {
    gl.color4f(color[0], color[1], color[2], 1.0);
    gl.begin(gl::QUADS);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        gl.vertex4f(x, y, 0.0, 1.0);
    }
    gl.end();
}

#[test]
fn list_state_starts_at_the_spec_values_and_follows_new_and_end_list() {
    with_gl(|gl| {
        assert_eq!(int(gl, gl::LIST_BASE), 0);
        assert_eq!(int(gl, gl::LIST_INDEX), 0);
        assert_eq!(int(gl, gl::LIST_MODE), 0);
        assert!(int(gl, gl::MAX_LIST_NESTING) >= 64);
        gl.new_list(5, gl::COMPILE);
        assert_eq!(int(gl, gl::LIST_INDEX), 5);
        assert_eq!(int(gl, gl::LIST_MODE), gl::COMPILE as i32);
        gl.end_list();
        assert_eq!((int(gl, gl::LIST_INDEX), int(gl, gl::LIST_MODE)), (0, 0));
        gl.new_list(6, gl::COMPILE_AND_EXECUTE);
        assert_eq!(int(gl, gl::LIST_MODE), gl::COMPILE_AND_EXECUTE as i32);
        gl.end_list();
        gl.list_base(17);
        assert_eq!(int(gl, gl::LIST_BASE), 17);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn list_commands_report_the_spec_errors_and_change_nothing() {
    with_gl(|gl| {
        gl.new_list(0, gl::COMPILE);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        assert_eq!(int(gl, gl::LIST_INDEX), 0);
        gl.new_list(1, gl::RENDER);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        assert_eq!(int(gl, gl::LIST_INDEX), 0);
        gl.end_list();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);

        gl.new_list(1, gl::COMPILE);
        gl.new_list(2, gl::COMPILE);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(int(gl, gl::LIST_INDEX), 1, "the first list is still being defined");
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(gl.is_list(1), gl::TRUE);
        assert_eq!(gl.is_list(2), gl::FALSE);

        assert_eq!(gl.gen_lists(-1), 0);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        assert_eq!(gl.gen_lists(0), 0);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.delete_lists(1, -1);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        assert_eq!(gl.is_list(1), gl::TRUE, "the failed delete kept the list");

        gl.call_lists(1, gl::DOUBLE, &[0; 8]);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        gl.call_lists(-1, gl::UNSIGNED_BYTE, &[]);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);

        // Not between Begin and End: NewList, EndList, GenLists, DeleteLists, IsList,
        // ListBase. CallList is allowed there.
        gl.begin(gl::POINTS);
        gl.new_list(3, gl::COMPILE);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(int(gl, gl::LIST_INDEX), 0);
        gl.begin(gl::POINTS);
        gl.list_base(4);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(int(gl, gl::LIST_BASE), 0);
        gl.begin(gl::POINTS);
        gl.call_list(1);
        gl.end();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn gen_lists_returns_a_run_of_empty_lists_and_delete_lists_frees_a_range() {
    with_gl(|gl| {
        let first = gl.gen_lists(3);
        assert_ne!(first, 0);
        for name in first..first + 3 {
            assert_eq!(gl.is_list(name), gl::TRUE, "list {name}");
        }
        assert_eq!(gl.is_list(first + 3), gl::FALSE);
        assert_eq!(gl.is_list(0), gl::FALSE);
        let next = gl.gen_lists(2);
        assert!(next >= first + 3);
        gl.delete_lists(first, 2);
        assert_eq!(gl.is_list(first), gl::FALSE);
        assert_eq!(gl.is_list(first + 1), gl::FALSE);
        assert_eq!(gl.is_list(first + 2), gl::TRUE);
        // Unused names in the range are ignored; an empty list calls fine.
        gl.delete_lists(first + 1, 0);
        gl.delete_lists(1000, 10);
        gl.call_list(first + 2);
        gl.call_list(first);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn compile_defers_commands_and_compile_and_execute_runs_them_too() {
    with_gl(|gl| {
        clear(gl);
        gl.new_list(1, gl::COMPILE);
        gl.clear_color(1.0, 0.0, 0.0, 1.0);
        quad(gl, [0.0, 1.0, 0.0]);
        gl.end_list();
        // Nothing ran: not the clear colour, the colour, nor the quad.
        let mut cc = [0f32; 4];
        gl.get_floatv(gl::COLOR_CLEAR_VALUE, &mut cc);
        assert_eq!(cc, [0.0; 4]);
        assert_eq!(current_color(gl), [1.0; 4]);
        assert_eq!(pixel(gl, 3, 3), [0, 0, 0, 0]);
        gl.call_list(1);
        gl.get_floatv(gl::COLOR_CLEAR_VALUE, &mut cc);
        assert_eq!(cc, [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(current_color(gl), [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(pixel(gl, 3, 3), [0, 255, 0, 255]);

        clear(gl);
        gl.new_list(2, gl::COMPILE_AND_EXECUTE);
        quad(gl, [0.0, 0.0, 1.0]);
        assert_eq!(current_color(gl), [0.0, 0.0, 1.0, 1.0], "executed while compiled");
        gl.end_list();
        assert_eq!(pixel(gl, 3, 3), [0, 0, 255, 255]);
        clear(gl);
        gl.call_list(2);
        assert_eq!(pixel(gl, 3, 3), [0, 0, 255, 255]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn errors_of_compiled_commands_are_raised_when_the_list_executes() {
    with_gl(|gl| {
        gl.new_list(1, gl::COMPILE);
        gl.enable(0x1234);
        gl.matrix_mode(gl::MODELVIEW);
        gl.pop_matrix(); // underflow, at execution
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.call_list(1);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM, "the first error wins");
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.call_list(1);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);

        // COMPILE_AND_EXECUTE raises them now, and again when called.
        gl.new_list(2, gl::COMPILE_AND_EXECUTE);
        gl.pop_matrix();
        assert_eq!(gl.get_error(), gl::STACK_UNDERFLOW);
        gl.end_list();
        gl.call_list(2);
        assert_eq!(gl.get_error(), gl::STACK_UNDERFLOW);

        // A compiled command not legal between Begin and End errors there at execution.
        gl.new_list(3, gl::COMPILE);
        gl.begin(gl::TRIANGLES);
        gl.shade_model(gl::FLAT);
        gl.end();
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.call_list(3);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(int(gl, gl::SHADE_MODEL), gl::SMOOTH as i32);
    })
}

#[test]
fn commands_that_are_not_compiled_execute_at_once() {
    with_gl(|gl| {
        let mut buffers = [0u32; 1];
        gl.new_list(1, gl::COMPILE);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
        gl.gen_buffers(1, &mut buffers);
        let inner = gl.gen_lists(1);
        gl.enable(gl::BLEND); // compiled
        assert_eq!(gl.is_enabled(gl::VERTEX_ARRAY), gl::TRUE);
        assert_eq!(gl.is_enabled(gl::BLEND), gl::FALSE);
        assert_eq!(int(gl, gl::UNPACK_ALIGNMENT), 1);
        gl.end_list();
        assert_ne!(buffers[0], 0);
        assert_eq!(gl.is_buffer(buffers[0]), gl::FALSE, "named, not yet bound");
        assert_eq!(gl.is_list(inner), gl::TRUE);
        gl.disable_client_state(gl::VERTEX_ARRAY);
        gl.call_list(1);
        assert_eq!(gl.is_enabled(gl::VERTEX_ARRAY), gl::FALSE, "client state was not compiled");
        assert_eq!(gl.is_enabled(gl::BLEND), gl::TRUE);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

/// Makes lists `names`, list `n` translating by `n` along x.
fn translating_lists(gl: &mut Gl, names: std::ops::RangeInclusive<u32>) {
    for n in names {
        gl.new_list(n, gl::COMPILE);
        gl.translatef(n as f32, 0.0, 0.0);
        gl.end_list();
    }
}

#[test]
fn nesting_past_the_limit_is_ignored() {
    with_gl(|gl| {
        let limit = int(gl, gl::MAX_LIST_NESTING) as f32;
        // A list that calls itself runs once per nesting level; recording the call is
        // no error.
        gl.new_list(1, gl::COMPILE);
        gl.translatef(1.0, 0.0, 0.0);
        gl.call_list(1);
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.call_list(1);
        assert_eq!(translation_x(gl), limit);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // A chain of 100 lists, each calling the next: the first `limit` run.
        gl.load_identity();
        for n in 10..110 {
            gl.new_list(n, gl::COMPILE);
            gl.translatef(1.0, 0.0, 0.0);
            gl.call_list(n + 1);
            gl.end_list();
        }
        gl.call_list(10);
        assert_eq!(translation_x(gl), limit);
        // glCallLists counts as one level per name, at the same depth.
        gl.load_identity();
        gl.call_lists(2, gl::UNSIGNED_BYTE, &[100, 105]);
        assert_eq!(translation_x(gl), 10.0 + 5.0);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn call_lists_reads_every_type_and_adds_the_base() {
    with_gl(|gl| {
        translating_lists(gl, 1..=300);
        let check = |gl: &mut Gl, base: u32, n: i32, ty: u32, bytes: &[u8], expected: f32| {
            gl.load_identity();
            gl.list_base(base);
            gl.call_lists(n, ty, bytes);
            assert_eq!(gl.get_error(), gl::NO_ERROR, "type 0x{ty:04X}");
            assert_eq!(translation_x(gl), expected, "type 0x{ty:04X}");
        };
        let bytes = [1i8, 2, -1].map(|b| b as u8);
        check(gl, 10, 3, gl::BYTE, &bytes, 11.0 + 12.0 + 9.0);
        check(gl, 0, 3, gl::UNSIGNED_BYTE, &[1, 2, 200], 203.0);
        let shorts: Vec<u8> = [-1i16, 7].iter().flat_map(|s| s.to_ne_bytes()).collect();
        check(gl, 5, 2, gl::SHORT, &shorts, 4.0 + 12.0);
        let ushorts: Vec<u8> = [260u16, 3].iter().flat_map(|s| s.to_ne_bytes()).collect();
        check(gl, 0, 2, gl::UNSIGNED_SHORT, &ushorts, 263.0);
        let ints: Vec<u8> = [-3i32, 4].iter().flat_map(|s| s.to_ne_bytes()).collect();
        check(gl, 6, 2, gl::INT, &ints, 3.0 + 10.0);
        let uints: Vec<u8> = [299u32].iter().flat_map(|s| s.to_ne_bytes()).collect();
        check(gl, 1, 1, gl::UNSIGNED_INT, &uints, 300.0);
        let floats: Vec<u8> = [2.75f32, 8.0].iter().flat_map(|s| s.to_ne_bytes()).collect();
        check(gl, 0, 2, gl::FLOAT, &floats, 10.0);
        check(gl, 0, 2, gl::_2_BYTES, &[1, 2, 0, 5], 258.0 + 5.0);
        check(gl, 0, 1, gl::_3_BYTES, &[0, 1, 3], 259.0);
        check(gl, 0, 1, gl::_4_BYTES, &[0, 0, 1, 4], 260.0);
        // Names that are no list are skipped; n = 0 calls nothing.
        check(gl, 0, 2, gl::UNSIGNED_SHORT, &[0xE8, 0x03, 0x01, 0x00], 1.0);
        check(gl, 0, 0, gl::UNSIGNED_BYTE, &[], 0.0);
    })
}

#[test]
fn call_lists_in_a_list_reads_its_names_now_and_the_base_at_execution() {
    with_gl(|gl| {
        translating_lists(gl, 1..=20);
        let mut names = vec![1u8, 2];
        gl.new_list(100, gl::COMPILE);
        gl.call_lists(2, gl::UNSIGNED_BYTE, &names);
        gl.list_base(10);
        gl.call_lists(1, gl::UNSIGNED_BYTE, &names);
        gl.call_lists(1, 0x1234, &names); // an error at execution
        gl.end_list();
        names[0] = 5;
        assert_eq!((gl.get_error(), int(gl, gl::LIST_BASE)), (gl::NO_ERROR, 0));
        gl.list_base(3);
        gl.call_list(100);
        assert_eq!(translation_x(gl), 4.0 + 5.0 + 11.0);
        assert_eq!(int(gl, gl::LIST_BASE), 10);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
    })
}

#[test]
fn a_deleted_list_is_skipped_by_the_lists_that_call_it() {
    with_gl(|gl| {
        translating_lists(gl, 2..=2);
        gl.new_list(1, gl::COMPILE);
        gl.translatef(1.0, 0.0, 0.0);
        gl.call_list(2);
        gl.end_list();
        gl.call_list(1);
        assert_eq!(translation_x(gl), 3.0);
        gl.delete_lists(2, 1);
        gl.load_identity();
        gl.call_list(1);
        assert_eq!(translation_x(gl), 1.0);
        // Redefined, the new list is called.
        gl.new_list(2, gl::COMPILE);
        gl.translatef(10.0, 0.0, 0.0);
        gl.end_list();
        gl.load_identity();
        gl.call_list(1);
        assert_eq!(translation_x(gl), 11.0);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn a_list_replaces_the_old_one_at_end_list_and_may_call_it_while_compiled() {
    with_gl(|gl| {
        translating_lists(gl, 4..=4);
        gl.new_list(4, gl::COMPILE_AND_EXECUTE);
        gl.call_list(4); // the old list 4 executes now; the new one calls itself later
        assert_eq!(translation_x(gl), 4.0);
        gl.translatef(1.0, 0.0, 0.0);
        gl.end_list();
        gl.load_identity();
        gl.call_list(4);
        assert_eq!(translation_x(gl), int(gl, gl::MAX_LIST_NESTING) as f32);
    })
}

#[test]
fn lists_belong_to_the_share_group() {
    let a = Context::builder(4, 4).build().unwrap();
    let b = Context::builder(4, 4).share_with(&a).build().unwrap();
    let c = Context::builder(4, 4).build().unwrap();
    let name = a
        .with(|gl| {
            let name = gl.gen_lists(1);
            gl.new_list(name, gl::COMPILE);
            gl.translatef(5.0, 0.0, 0.0);
            gl.end_list();
            name
        })
        .unwrap();
    b.with(|gl| {
        assert_eq!(gl.is_list(name), gl::TRUE);
        gl.call_list(name);
        assert_eq!(translation_x(gl), 5.0);
        // A list defined in b is seen in a; the list being defined in one context is
        // that context's alone.
        gl.new_list(name + 1, gl::COMPILE);
    })
    .unwrap();
    a.with(|gl| {
        assert_eq!(int(gl, gl::LIST_INDEX), 0);
        assert_eq!(gl.is_list(name + 1), gl::FALSE);
    })
    .unwrap();
    b.with(|gl| gl.end_list()).unwrap();
    a.with(|gl| assert_eq!(gl.is_list(name + 1), gl::TRUE)).unwrap();
    c.with(|gl| {
        assert_eq!(gl.is_list(name), gl::FALSE);
        gl.call_list(name);
        assert_eq!(translation_x(gl), 0.0);
    })
    .unwrap();
}

#[test]
fn the_list_base_is_saved_by_the_list_bit() {
    with_gl(|gl| {
        gl.list_base(7);
        gl.push_attrib(gl::LIST_BIT);
        gl.list_base(9);
        gl.pop_attrib();
        assert_eq!(int(gl, gl::LIST_BASE), 7);
        gl.push_attrib(gl::CURRENT_BIT | gl::ENABLE_BIT);
        gl.list_base(9);
        gl.pop_attrib();
        assert_eq!(int(gl, gl::LIST_BASE), 9, "other groups leave it alone");
        gl.push_attrib(gl::ALL_ATTRIB_BITS);
        gl.list_base(1);
        gl.pop_attrib();
        assert_eq!(int(gl, gl::LIST_BASE), 9);
    })
}

#[test]
fn vertex_arrays_are_dereferenced_when_the_list_is_compiled() {
    with_gl(|gl| {
        clear(gl);
        let mut positions: Vec<f32> = vec![-1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
        let mut colors: Vec<u8> = [255u8, 0, 0, 255].repeat(4);
        gl.vertex_pointer(2, gl::FLOAT, 0, positions.as_ptr() as usize);
        gl.color_pointer(4, gl::UNSIGNED_BYTE, 0, colors.as_ptr() as usize);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.enable_client_state(gl::COLOR_ARRAY);
        let indices: [u8; 4] = [0, 1, 2, 3];
        gl.new_list(1, gl::COMPILE);
        // SAFETY: the arrays hold four vertices.
        unsafe { gl.draw_arrays(gl::QUADS, 0, 4) };
        gl.end_list();
        gl.new_list(2, gl::COMPILE);
        // SAFETY: as above; the indices are client memory.
        unsafe { gl.draw_elements(gl::QUADS, 4, gl::UNSIGNED_BYTE, indices.as_ptr() as usize) };
        gl.end_list();
        assert_eq!(pixel(gl, 4, 4), [0, 0, 0, 0], "compiled, not drawn");
        // The arrays change and go away: the lists draw what they read.
        colors.iter_mut().for_each(|c| *c = 0);
        positions.iter_mut().for_each(|p| *p = 0.0);
        gl.disable_client_state(gl::VERTEX_ARRAY);
        gl.disable_client_state(gl::COLOR_ARRAY);
        drop((positions, colors));
        gl.call_list(1);
        assert_eq!(pixel(gl, 4, 4), [255, 0, 0, 255]);
        clear(gl);
        gl.call_list(2);
        assert_eq!(pixel(gl, 4, 4), [255, 0, 0, 255]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn array_draw_errors_in_a_list_are_raised_at_execution() {
    with_gl(|gl| {
        let positions = [0f32; 8];
        gl.vertex_pointer(2, gl::FLOAT, 0, positions.as_ptr() as usize);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.new_list(1, gl::COMPILE);
        // SAFETY: nothing is read: every call here is an error.
        unsafe {
            gl.draw_arrays(gl::QUADS, 0, -1);
            gl.draw_arrays(0x1234, 0, 4);
            gl.draw_elements(gl::QUADS, 4, gl::FLOAT, 0);
            gl.array_element(-1);
        }
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.call_list(1);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        gl.delete_lists(1, 1);
        gl.new_list(1, gl::COMPILE);
        // SAFETY: as above.
        unsafe { gl.draw_arrays(0x1234, 0, 4) };
        gl.end_list();
        gl.call_list(1);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
    })
}

#[test]
fn pixels_are_unpacked_with_the_modes_of_the_compile() {
    with_gl(|gl| {
        clear(gl);
        // A 2×1 RGB image with alignment 1: 6 bytes.
        let mut image = vec![255u8, 0, 0, 0, 255, 0];
        gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
        gl.raster_pos4f(-1.0, -1.0, 0.0, 1.0);
        gl.new_list(1, gl::COMPILE);
        gl.draw_pixels(2, 1, gl::RGB, gl::UNSIGNED_BYTE, &image);
        gl.end_list();
        image.iter_mut().for_each(|b| *b = 9);
        gl.pixel_storei(gl::UNPACK_ALIGNMENT, 8);
        gl.pixel_storei(gl::UNPACK_SKIP_PIXELS, 1);
        gl.call_list(1);
        assert_eq!(pixel(gl, 0, 0), [255, 0, 0, 255]);
        assert_eq!(pixel(gl, 1, 0), [0, 255, 0, 255]);
        assert_eq!(int(gl, gl::UNPACK_ALIGNMENT), 8, "the unpack modes are back");
        assert_eq!(gl.get_error(), gl::NO_ERROR);

        // A bitmap: one row of 8 bits, 0b1010_0000, moving the raster position.
        clear(gl);
        gl.pixel_storei(gl::UNPACK_SKIP_PIXELS, 0);
        gl.color4f(1.0, 1.0, 1.0, 1.0);
        gl.raster_pos4f(-1.0, -1.0, 0.0, 1.0);
        let mut bits = vec![0b1010_0000u8];
        gl.new_list(2, gl::COMPILE);
        gl.bitmap(8, 1, 0.0, 0.0, 0.0, 1.0, &bits);
        gl.end_list();
        bits[0] = 0;
        gl.call_list(2);
        gl.call_list(2);
        for y in 0..2 {
            assert_eq!(pixel(gl, 0, y)[0], 255);
            assert_eq!(pixel(gl, 1, y)[0], 0);
            assert_eq!(pixel(gl, 2, y)[0], 255);
        }
        // Too few bytes at compile time: an error when the list executes.
        gl.new_list(3, gl::COMPILE);
        gl.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &[0; 3]);
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.call_list(3);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
    })
}

#[test]
fn polygon_stipple_and_pixel_maps_are_captured_at_compile_time() {
    with_gl(|gl| {
        let mut pattern = vec![0xFFu8; 128];
        gl.new_list(1, gl::COMPILE);
        gl.polygon_stipple(&pattern);
        gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 2, &[0.25, 0.5]);
        gl.end_list();
        pattern.iter_mut().for_each(|b| *b = 0);
        gl.polygon_stipple(&pattern);
        gl.call_list(1);
        let mut out = [0u8; 128];
        gl.get_polygon_stipple(&mut out);
        assert!(out.iter().all(|&b| b == 0xFF));
        assert_eq!(int(gl, gl::PIXEL_MAP_R_TO_R_SIZE), 2);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn a_stored_batch_takes_the_current_attributes_it_does_not_set() {
    with_gl(|gl| {
        gl.new_list(1, gl::COMPILE);
        gl.begin(gl::QUADS);
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            gl.vertex4f(x, y, 0.0, 1.0);
        }
        gl.end();
        gl.end_list();
        for color in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
            clear(gl);
            gl.color4f(color[0], color[1], color[2], 1.0);
            gl.call_list(1);
            let expected = color.map(|c| (c * 255.0) as u8);
            assert_eq!(pixel(gl, 4, 4)[..3], expected);
        }
        // A batch that sets the colour after two vertices: the first two take the
        // current colour (flat shading uses the last vertex's: the batch's own).
        gl.new_list(2, gl::COMPILE);
        gl.begin(gl::TRIANGLES);
        gl.vertex4f(-1.0, -1.0, 0.0, 1.0);
        gl.vertex4f(1.0, -1.0, 0.0, 1.0);
        gl.color4f(0.0, 0.0, 1.0, 1.0);
        gl.vertex4f(-1.0, 1.0, 0.0, 1.0);
        gl.color4f(0.5, 0.5, 0.5, 1.0);
        gl.end();
        gl.end_list();
        gl.color4f(1.0, 0.0, 0.0, 1.0);
        clear(gl);
        gl.call_list(2);
        // Smooth shading: the corner at (-1, -1) is red, the top one blue.
        let (bottom, top) = (pixel(gl, 0, 0), pixel(gl, 0, 6));
        assert!(bottom[0] > 180 && bottom[2] < 60, "{bottom:?}");
        assert!(top[2] > 180 && top[0] < 60, "{top:?}");
        assert_eq!(current_color(gl), [0.5, 0.5, 0.5, 1.0], "the batch's last colour is current");

        // A batch that sets the colour the compile assumed (white, the initial one)
        // after its first vertex: that vertex still takes the current colour.
        gl.new_list(3, gl::COMPILE);
        gl.begin(gl::TRIANGLES);
        gl.vertex4f(-1.0, -1.0, 0.0, 1.0);
        gl.color4f(1.0, 1.0, 1.0, 1.0);
        gl.vertex4f(1.0, -1.0, 0.0, 1.0);
        gl.vertex4f(-1.0, 1.0, 0.0, 1.0);
        gl.end();
        gl.end_list();
        gl.color4f(1.0, 0.0, 0.0, 1.0);
        clear(gl);
        gl.call_list(3);
        let (corner, far) = (pixel(gl, 0, 0), pixel(gl, 0, 6));
        assert!(corner[0] > 200 && corner[1] < 60, "{corner:?}");
        assert!(far[1] > 180, "{far:?}");
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn a_list_with_a_batch_called_inside_begin_end_behaves_as_its_commands() {
    with_gl(|gl| {
        clear(gl);
        gl.new_list(1, gl::COMPILE);
        gl.begin(gl::TRIANGLES);
        gl.color4f(0.0, 1.0, 0.0, 1.0);
        gl.vertex4f(-1.0, -1.0, 0.0, 1.0);
        gl.vertex4f(3.0, -1.0, 0.0, 1.0);
        gl.end();
        gl.end_list();
        gl.begin(gl::TRIANGLES);
        // The list's Begin fails (INVALID_OPERATION); its two vertices and the next one
        // make a triangle, which the list's End draws.
        gl.call_list(1);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert!(!gl.in_begin_end());
        assert_eq!(pixel(gl, 4, 4), [0, 0, 0, 0], "two vertices: no triangle");
        gl.begin(gl::TRIANGLES);
        gl.vertex4f(-1.0, 3.0, 0.0, 1.0);
        gl.call_list(1);
        assert_eq!(pixel(gl, 4, 4), [0, 255, 0, 255]);
    })
}

/// Draws a lit, smooth- and flat-shaded fan of triangles with normals inside and
/// outside Begin/End, with a material change between runs and matrices around it.
fn lit_scene(gl: &mut Gl) {
    gl.push_matrix();
    gl.rotatef(20.0, 0.0, 0.0, 1.0);
    gl.normal3f(0.0, 0.0, 1.0);
    gl.begin(gl::TRIANGLE_FAN);
    gl.vertex4f(0.0, 0.0, 0.0, 1.0);
    for i in 0..=12 {
        let a = i as f32 * std::f32::consts::TAU / 12.0;
        gl.normal3f(a.cos() * 0.5, a.sin() * 0.5, 0.7);
        gl.vertex4f(a.cos() * 0.9, a.sin() * 0.9, 0.0, 1.0);
    }
    gl.end();
    gl.materialfv(gl::FRONT, gl::DIFFUSE, &[0.2, 0.9, 0.3, 1.0]);
    gl.shade_model(gl::FLAT);
    gl.begin(gl::QUADS);
    gl.vertex4f(-0.2, -0.2, 0.1, 1.0);
    gl.vertex4f(0.2, -0.2, 0.1, 1.0);
    gl.normal3f(0.3, 0.3, 0.9);
    gl.vertex4f(0.2, 0.2, 0.1, 1.0);
    gl.vertex4f(-0.2, 0.2, 0.1, 1.0);
    gl.end();
    gl.pop_matrix();
}

#[test]
fn a_list_draws_what_its_commands_draw() {
    let render = |through_list: bool| {
        let ctx = Context::builder(32, 32).build().unwrap();
        ctx.with(|gl| {
            gl.enable(gl::LIGHTING);
            gl.enable(gl::LIGHT0);
            gl.lightfv(gl::LIGHT0, gl::POSITION, &[1.0, 1.0, 2.0, 0.0]);
            if through_list {
                gl.new_list(1, gl::COMPILE);
                lit_scene(gl);
                gl.end_list();
                gl.normal3f(1.0, 0.0, 0.0);
                gl.shade_model(gl::SMOOTH);
                gl.call_list(1);
            } else {
                lit_scene(gl);
            }
            let mut out = vec![0u8; 32 * 32 * 4];
            gl.read_pixels(0, 0, 32, 32, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            let mut n = [0f32; 3];
            gl.get_floatv(gl::CURRENT_NORMAL, &mut n);
            (out, n)
        })
        .unwrap()
    };
    let (direct, direct_normal) = render(false);
    let (listed, listed_normal) = render(true);
    assert!(direct.iter().any(|&b| b != 0));
    assert!(direct == listed, "the list's pixels differ from the commands'");
    assert_eq!(direct_normal, listed_normal);
}

/// A small deterministic generator (xorshift) for the random sequences below.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    fn float(&mut self) -> f32 {
        (self.below(2001) as f32 - 1000.0) / 1000.0
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len() as u64) as usize]
    }
}

/// One random command (valid or not): what a program might put in a list.
fn random_command(rng: &mut Rng, gl: &mut Gl) {
    let caps = [gl::LIGHTING, gl::LIGHT0, gl::DEPTH_TEST, gl::BLEND, gl::CULL_FACE, gl::FOG, gl::NORMALIZE];
    let caps_and_bad = [gl::LIGHTING, gl::COLOR_MATERIAL, gl::DEPTH_TEST, gl::BLEND, 0x1234];
    let modes = [gl::TRIANGLES, gl::QUADS, gl::TRIANGLE_STRIP, gl::POLYGON, gl::LINES, gl::POINTS, 0x77];
    match rng.below(24) {
        0 => gl.enable(rng.pick(&caps)),
        1 => gl.disable(rng.pick(&caps_and_bad)),
        2 => gl.color4f(rng.float().abs(), rng.float().abs(), rng.float().abs(), 1.0),
        3 => gl.normal3f(rng.float(), rng.float(), rng.float()),
        4..=7 => {
            // A Begin/End run of vertices and attributes, sometimes with a material, a
            // command not allowed inside, or no End.
            gl.begin(rng.pick(&modes));
            for _ in 0..rng.below(9) {
                match rng.below(12) {
                    0 => gl.color4f(rng.float().abs(), rng.float().abs(), 0.5, 1.0),
                    1 => gl.normal3f(rng.float(), rng.float(), 1.0),
                    2 => gl.materialfv(gl::FRONT, gl::DIFFUSE, &[rng.float().abs(), 0.3, 0.6, 1.0]),
                    3 => gl.translatef(0.1, 0.0, 0.0),
                    4 => gl.multi_tex_coord4f(gl::TEXTURE0 + rng.below(12) as u32, 0.5, 0.5, 0.0, 1.0),
                    5 => gl.edge_flag(rng.below(2) as u8),
                    _ => gl.vertex4f(rng.float(), rng.float(), rng.float() * 0.5, 1.0),
                }
            }
            if rng.below(8) != 0 {
                gl.end();
            }
        }
        8 => gl.translatef(rng.float(), rng.float(), 0.0),
        9 => gl.rotatef(rng.float() * 180.0, 0.0, 0.0, 1.0),
        10 => gl.scalef(1.0 + rng.float() * 0.5, 1.0, 1.0),
        11 => gl.push_matrix(),
        12 => gl.pop_matrix(),
        13 => gl.matrix_mode(rng.pick(&[gl::MODELVIEW, gl::PROJECTION, gl::MODELVIEW, 0x1234])),
        14 => gl.load_identity(),
        15 => gl.materialfv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[rng.float().abs(), 0.2, 0.7, 1.0]),
        16 => gl.lightfv(gl::LIGHT0, gl::POSITION, &[rng.float(), rng.float(), 1.0, 0.0]),
        17 => gl.shade_model(rng.pick(&[gl::FLAT, gl::SMOOTH, 0x1234])),
        18 => gl.rectf(rng.float(), rng.float(), rng.float(), rng.float()),
        19 => {
            gl.clear_color(rng.float().abs(), 0.1, 0.2, 1.0);
            gl.clear(rng.pick(&[gl::COLOR_BUFFER_BIT, gl::DEPTH_BUFFER_BIT | gl::COLOR_BUFFER_BIT, 0x8]));
        }
        20 => gl.blend_func(rng.pick(&[gl::SRC_ALPHA, gl::ONE, 0x1234]), gl::ONE_MINUS_SRC_ALPHA),
        21 => gl.depth_func(rng.pick(&[gl::LESS, gl::ALWAYS, gl::GREATER, 0x1234])),
        22 => gl.push_attrib(rng.pick(&[
            gl::CURRENT_BIT,
            gl::ENABLE_BIT | gl::LIGHTING_BIT,
            gl::ALL_ATTRIB_BITS,
        ])),
        _ => gl.pop_attrib(),
    }
}

/// The state a random sequence leaves: pixels, the first error, and some queries.
fn outcome(gl: &mut Gl) -> (Vec<u8>, u32, Vec<f32>) {
    let first_error = gl.get_error();
    if gl.in_begin_end() {
        gl.end();
        gl.get_error();
    }
    let mut pixels = vec![0u8; 16 * 16 * 4];
    gl.read_pixels(0, 0, 16, 16, gl::RGBA, gl::UNSIGNED_BYTE, &mut pixels);
    let mut values = Vec::new();
    for (pname, n) in [
        (gl::CURRENT_COLOR, 4),
        (gl::CURRENT_NORMAL, 3),
        (gl::MODELVIEW_MATRIX, 16),
        (gl::PROJECTION_MATRIX, 16),
        (gl::MATRIX_MODE, 1),
        (gl::SHADE_MODEL, 1),
        (gl::MODELVIEW_STACK_DEPTH, 1),
        (gl::ATTRIB_STACK_DEPTH, 1),
        (gl::LIGHTING, 1),
        (gl::BLEND, 1),
        (gl::DEPTH_FUNC, 1),
    ] {
        let mut v = vec![0f32; n];
        gl.get_floatv(pname, &mut v);
        values.extend(v);
    }
    (pixels, first_error, values)
}

#[test]
fn random_sequences_draw_and_err_the_same_from_a_list() {
    let (mut drew, mut erred) = (0, 0);
    for seed in 1..=300u64 {
        let run = |how: u32| {
            let ctx = Context::builder(16, 16).depth_bits(24).build().unwrap();
            ctx.with(|gl| {
                let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15));
                let count = 20 + rng.below(60);
                match how {
                    0 => (0..count).for_each(|_| random_command(&mut rng, gl)),
                    _ => {
                        gl.new_list(1, if how == 1 { gl::COMPILE } else { gl::COMPILE_AND_EXECUTE });
                        (0..count).for_each(|_| random_command(&mut rng, gl));
                        // A run left open is closed for the list's sake, not the commands'.
                        gl.end_list();
                        if how == 1 {
                            assert_eq!(
                                gl.get_error(),
                                gl::NO_ERROR,
                                "seed {seed}: errors wait for execution"
                            );
                            gl.call_list(1);
                        }
                    }
                }
                outcome(gl)
            })
            .unwrap()
        };
        let direct = run(0);
        let listed = run(1);
        let compiled_and_executed = run(2);
        assert!(direct.0 == listed.0, "seed {seed}: the list's pixels differ");
        assert_eq!((direct.1, &direct.2), (listed.1, &listed.2), "seed {seed}: list");
        assert!(direct.0 == compiled_and_executed.0, "seed {seed}: COMPILE_AND_EXECUTE's pixels differ");
        assert_eq!((direct.1, &direct.2), (compiled_and_executed.1, &compiled_and_executed.2), "seed {seed}");
        drew += direct.0.chunks_exact(4).any(|p| p[..3] != direct.0[..3]) as u32;
        erred += (direct.1 != gl::NO_ERROR) as u32;
    }
    // The sequences are worth comparing: most draw something, many err.
    assert!(drew >= 150 && erred >= 75, "{drew} drew, {erred} erred");
}

#[test]
fn arrays_and_indices_in_buffer_objects_are_read_when_the_list_is_compiled() {
    with_gl(|gl| {
        let vertices: Vec<u8> =
            [-1f32, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0].iter().flat_map(|f| f.to_ne_bytes()).collect();
        let indices = [0u16, 1, 2, 0, 2, 3];
        let index_bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_ne_bytes()).collect();
        let mut names = [0u32; 2];
        gl.gen_buffers(2, &mut names);
        gl.bind_buffer(gl::ARRAY_BUFFER, names[0]);
        gl.buffer_data(gl::ARRAY_BUFFER, vertices.len() as isize, Some(&vertices), gl::STATIC_DRAW);
        gl.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, names[1]);
        gl.buffer_data(
            gl::ELEMENT_ARRAY_BUFFER,
            index_bytes.len() as isize,
            Some(&index_bytes),
            gl::STATIC_DRAW,
        );
        gl.vertex_pointer(2, gl::FLOAT, 0, 0);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.color4f(0.0, 1.0, 0.0, 1.0);
        gl.new_list(1, gl::COMPILE);
        // SAFETY: the arrays and indices are in buffer objects.
        unsafe { gl.draw_elements(gl::TRIANGLES, 6, gl::UNSIGNED_SHORT, 0) };
        gl.end_list();
        // New contents, then no buffers at all: the list keeps what it read.
        gl.buffer_sub_data(gl::ELEMENT_ARRAY_BUFFER, 0, index_bytes.len() as isize, &[0; 12]);
        gl.delete_buffers(2, &names);
        gl.disable_client_state(gl::VERTEX_ARRAY);
        clear(gl);
        gl.call_list(1);
        assert_eq!(pixel(gl, 1, 6), [0, 255, 0, 255]);
        assert_eq!(pixel(gl, 6, 1), [0, 255, 0, 255]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // A mapped buffer at compile time: the error waits for the execution.
        gl.gen_buffers(1, &mut names[..1]);
        gl.bind_buffer(gl::ARRAY_BUFFER, names[0]);
        gl.buffer_data(gl::ARRAY_BUFFER, vertices.len() as isize, Some(&vertices), gl::STATIC_DRAW);
        gl.vertex_pointer(2, gl::FLOAT, 0, 0);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY);
        gl.new_list(2, gl::COMPILE);
        // SAFETY: the array is in a buffer object.
        unsafe { gl.draw_arrays(gl::QUADS, 0, 4) };
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.call_list(2);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
    })
}

#[test]
fn a_list_redefined_and_deleted_in_one_context_while_another_calls_it() {
    let a = Context::builder(8, 8).build().unwrap();
    let b = Context::builder(8, 8).share_with(&a).build().unwrap();
    a.with(|gl| {
        gl.new_list(1, gl::COMPILE);
        quad(gl, [1.0, 0.0, 0.0]);
        gl.end_list();
    })
    .unwrap();
    let caller = std::thread::spawn(move || {
        b.make_current().unwrap();
        for _ in 0..2000 {
            gl::CallList(1);
            // Whichever version ran (or none, while deleted), the frame is whole.
            let mut p = [0u8; 4];
            // SAFETY: four bytes for one RGBA pixel.
            unsafe { gl::ReadPixels(4, 4, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, p.as_mut_ptr().cast()) };
            assert!(p[3] == 0 || p == [255, 0, 0, 255] || p == [0, 0, 255, 255], "{p:?}");
        }
        assert_eq!(gl::GetError(), gl::NO_ERROR);
        Context::release_current();
    });
    for i in 0..2000 {
        a.with(|gl| match i % 3 {
            0 => gl.delete_lists(1, 1),
            _ => {
                gl.new_list(1, gl::COMPILE);
                quad(gl, if i % 2 == 0 { [1.0, 0.0, 0.0] } else { [0.0, 0.0, 1.0] });
                gl.end_list();
            }
        })
        .unwrap();
    }
    caller.join().unwrap();
}

// ---- Textures, evaluators, selection and feedback in lists ---------------------------

#[test]
fn texture_commands_compile_with_their_pixels_and_proxies_execute_at_once() {
    with_gl(|gl| {
        let mut texels = vec![10u8, 20, 30, 40, 50, 60, 70, 80];
        gl.new_list(1, gl::COMPILE);
        gl.bind_texture(gl::TEXTURE_2D, 5);
        gl.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            2,
            1,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels),
        );
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
        gl.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::DECAL as i32);
        gl.tex_sub_image_2d(gl::TEXTURE_2D, 0, 1, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &texels[..4]);
        // A proxy image is executed, not compiled (§5.4).
        gl.tex_image_2d(gl::PROXY_TEXTURE_2D, 0, gl::RGBA as i32, 8, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // Nothing of the list ran; the proxy did.
        assert_eq!(int(gl, gl::TEXTURE_BINDING_2D), 0);
        let mut w = [0];
        gl.get_tex_level_parameteriv(gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH, &mut w);
        assert_eq!(w, [8]);
        // The pixels were read at compile time.
        texels.fill(0);
        gl.call_list(1);
        assert_eq!(int(gl, gl::TEXTURE_BINDING_2D), 5);
        let mut out = [0u8; 8];
        gl.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(out, [10, 20, 30, 40, 10, 20, 30, 40]);
        let mut v = [0];
        gl.get_tex_parameteriv(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, &mut v);
        assert_eq!(v[0], gl::CLAMP_TO_EDGE as i32);
        gl.get_tex_enviv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &mut v);
        assert_eq!(v[0], gl::DECAL as i32);
        // Errors in a compiled texture command are raised when the list runs.
        gl.new_list(2, gl::COMPILE);
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::LINEAR as i32);
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.call_list(2);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
    });
}

#[test]
fn evaluators_and_names_compile() {
    with_gl(|gl| {
        // A line from (-0.5, 0) to (0.5, 0) as a one-segment evaluator, evaluated in a
        // list under feedback: the same values as immediate evaluation.
        let points = [-0.5f32, 0.0, 0.0, 0.5, 0.0, 0.0];
        let mut draw = |gl: &mut Gl| {
            gl.enable(gl::MAP1_VERTEX_3);
            gl.map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &points);
            gl.map_grid1f(2, 0.0, 1.0);
            gl.eval_mesh1(gl::LINE, 0, 2);
            gl.begin(gl::POINTS);
            gl.eval_coord1f(0.25);
            gl.eval_point1(1);
            gl.end();
            gl.pass_through(7.0);
        };
        let run = |gl: &mut Gl, f: &mut dyn FnMut(&mut Gl)| {
            let mut buffer = vec![-1.0f32; 256];
            // SAFETY: the buffer outlives the feedback mode, which ends below.
            unsafe { gl.feedback_buffer(buffer.len() as i32, gl::_2D, buffer.as_mut_ptr()) };
            gl.render_mode(gl::FEEDBACK);
            f(gl);
            let n = gl.render_mode(gl::RENDER);
            buffer.truncate(n.max(0) as usize);
            buffer
        };
        let immediate = run(gl, &mut draw);
        gl.disable(gl::MAP1_VERTEX_3);
        gl.map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &[0.0; 6]);
        gl.new_list(3, gl::COMPILE);
        draw(gl);
        gl.end_list();
        assert_eq!(gl.is_enabled(gl::MAP1_VERTEX_3), 0);
        let listed = run(gl, &mut |gl| gl.call_list(3));
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert!(immediate.len() > 10, "{immediate:?}");
        assert_eq!(listed, immediate);
        // Names: pushed by a list inside selection mode.
        gl.new_list(4, gl::COMPILE);
        gl.init_names();
        gl.push_name(42);
        gl.begin(gl::POINTS);
        gl.vertex4f(0.0, 0.0, 0.0, 1.0);
        gl.end();
        gl.end_list();
        let mut hits = vec![0u32; 16];
        // SAFETY: the buffer outlives the selection mode, which ends below.
        unsafe { gl.select_buffer(hits.len() as i32, hits.as_mut_ptr()) };
        gl.render_mode(gl::SELECT);
        gl.call_list(4);
        assert_eq!(gl.render_mode(gl::RENDER), 1);
        assert_eq!((hits[0], hits[3]), (1, 42));
    });
}
