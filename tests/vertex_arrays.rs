//! Vertex arrays (GL 2.1 §2.8), buffer objects as their sources (§2.9.1–2.9.2), generic
//! attributes (§2.7) and vertex array objects (GL 3.0 §2.10): each command's errors with
//! "nothing changed" checked after them, the queries, and draws read back.

use minigl::gl;
use minigl::{Context, Gl};

/// One GL command applied to a state machine, for tables of error cases.
type GlCall = dyn Fn(&mut Gl);

fn with_gl<R>(f: impl FnOnce(&mut Gl) -> R) -> R {
    Context::builder(4, 4).build().unwrap().with(f).unwrap()
}

fn ints(gl: &mut Gl, pname: u32) -> i32 {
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

/// The vertex array's (size, type, stride, pointer, buffer binding).
fn vertex_state(gl: &mut Gl) -> (i32, i32, i32, Option<usize>, i32) {
    (
        ints(gl, gl::VERTEX_ARRAY_SIZE),
        ints(gl, gl::VERTEX_ARRAY_TYPE),
        ints(gl, gl::VERTEX_ARRAY_STRIDE),
        gl.get_pointerv(gl::VERTEX_ARRAY_POINTER),
        ints(gl, gl::VERTEX_ARRAY_BUFFER_BINDING),
    )
}

/// A quad covering the whole 4×4 window in clip space, x y pairs.
const QUAD: [f32; 8] = [-1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];

#[test]
fn pointer_commands_reject_bad_sizes_types_and_strides_and_change_nothing() {
    with_gl(|gl| {
        gl.vertex_pointer(3, gl::SHORT, 8, 0x1000);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        let before = vertex_state(gl);
        assert_eq!(before, (3, gl::SHORT as i32, 8, Some(0x1000), 0));
        let cases: [(&GlCall, u32); 6] = [
            (&|gl| gl.vertex_pointer(1, gl::FLOAT, 0, 4), gl::INVALID_VALUE),
            (&|gl| gl.vertex_pointer(5, gl::FLOAT, 0, 4), gl::INVALID_VALUE),
            (&|gl| gl.vertex_pointer(2, gl::BYTE, 0, 4), gl::INVALID_ENUM),
            (&|gl| gl.vertex_pointer(2, gl::UNSIGNED_SHORT, 0, 4), gl::INVALID_ENUM),
            (&|gl| gl.vertex_pointer(2, gl::FLOAT, -1, 4), gl::INVALID_VALUE),
            (&|gl| gl.vertex_pointer(2, 0x1234, 0, 4), gl::INVALID_ENUM),
        ];
        for (i, (call, error)) in cases.iter().enumerate() {
            call(gl);
            assert_eq!(gl.get_error(), *error, "case {i}");
            assert_eq!(vertex_state(gl), before, "case {i}");
        }
        // Table 2.4, command by command: (call, expected error).
        let table: Vec<(&GlCall, u32)> = vec![
            (&|gl| gl.normal_pointer(gl::UNSIGNED_BYTE, 0, 4), gl::INVALID_ENUM),
            (&|gl| gl.normal_pointer(gl::BYTE, -4, 4), gl::INVALID_VALUE),
            (&|gl| gl.normal_pointer(gl::BYTE, 0, 4), gl::NO_ERROR),
            (&|gl| gl.color_pointer(2, gl::FLOAT, 0, 4), gl::INVALID_VALUE),
            (&|gl| gl.color_pointer(4, gl::UNSIGNED_INT, 0, 4), gl::NO_ERROR),
            (&|gl| gl.secondary_color_pointer(4, gl::FLOAT, 0, 4), gl::INVALID_VALUE),
            (&|gl| gl.secondary_color_pointer(3, gl::UNSIGNED_SHORT, 0, 4), gl::NO_ERROR),
            (&|gl| gl.index_pointer(gl::BYTE, 0, 4), gl::INVALID_ENUM),
            (&|gl| gl.index_pointer(gl::UNSIGNED_BYTE, 0, 4), gl::NO_ERROR),
            (&|gl| gl.fog_coord_pointer(gl::INT, 0, 4), gl::INVALID_ENUM),
            (&|gl| gl.fog_coord_pointer(gl::DOUBLE, 0, 4), gl::NO_ERROR),
            (&|gl| gl.tex_coord_pointer(0, gl::FLOAT, 0, 4), gl::INVALID_VALUE),
            (&|gl| gl.tex_coord_pointer(1, gl::UNSIGNED_BYTE, 0, 4), gl::INVALID_ENUM),
            (&|gl| gl.tex_coord_pointer(1, gl::SHORT, 0, 4), gl::NO_ERROR),
            (&|gl| gl.edge_flag_pointer(-1, 4), gl::INVALID_VALUE),
            (&|gl| gl.edge_flag_pointer(2, 4), gl::NO_ERROR),
            (&|gl| gl.vertex_attrib_pointer(16, 4, gl::FLOAT, 0, 0, 4), gl::INVALID_VALUE),
            (&|gl| gl.vertex_attrib_pointer(1, 5, gl::FLOAT, 0, 0, 4), gl::INVALID_VALUE),
            (&|gl| gl.vertex_attrib_pointer(1, 4, gl::BGRA, 0, 0, 4), gl::INVALID_ENUM),
            (&|gl| gl.vertex_attrib_pointer(1, 4, gl::FLOAT, 0, -2, 4), gl::INVALID_VALUE),
            (&|gl| gl.vertex_attrib_pointer(15, 1, gl::UNSIGNED_BYTE, 1, 3, 4), gl::NO_ERROR),
            (&|gl| gl.interleaved_arrays(gl::V2F, -1, 4), gl::INVALID_VALUE),
            (&|gl| gl.interleaved_arrays(gl::RGBA, 0, 4), gl::INVALID_ENUM),
        ];
        for (i, (call, error)) in table.iter().enumerate() {
            call(gl);
            assert_eq!(gl.get_error(), *error, "table 2.4 case {i}");
        }
        assert_eq!(ints(gl, gl::NORMAL_ARRAY_TYPE), gl::BYTE as i32);
        assert_eq!(ints(gl, gl::COLOR_ARRAY_TYPE), gl::UNSIGNED_INT as i32);
        assert_eq!(ints(gl, gl::SECONDARY_COLOR_ARRAY_SIZE), 3);
        assert_eq!(ints(gl, gl::INDEX_ARRAY_TYPE), gl::UNSIGNED_BYTE as i32);
        assert_eq!(ints(gl, gl::FOG_COORD_ARRAY_TYPE), gl::DOUBLE as i32);
        assert_eq!(ints(gl, gl::TEXTURE_COORD_ARRAY_SIZE), 1);
        assert_eq!(ints(gl, gl::EDGE_FLAG_ARRAY_STRIDE), 2);
        let mut v = [0; 1];
        gl.get_vertex_attribiv(15, gl::VERTEX_ATTRIB_ARRAY_NORMALIZED, &mut v);
        assert_eq!(v, [1]);
        gl.get_vertex_attribiv(15, gl::VERTEX_ATTRIB_ARRAY_STRIDE, &mut v);
        assert_eq!(v, [3]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn client_state_enables_follow_the_client_active_texture() {
    with_gl(|gl| {
        let caps = [
            gl::VERTEX_ARRAY,
            gl::NORMAL_ARRAY,
            gl::COLOR_ARRAY,
            gl::SECONDARY_COLOR_ARRAY,
            gl::INDEX_ARRAY,
            gl::FOG_COORD_ARRAY,
            gl::EDGE_FLAG_ARRAY,
            gl::TEXTURE_COORD_ARRAY,
        ];
        for cap in caps {
            assert_eq!(gl.is_enabled(cap), gl::FALSE);
            gl.enable_client_state(cap);
            assert_eq!(gl.is_enabled(cap), gl::TRUE);
            let mut b = [0];
            gl.get_booleanv(cap, &mut b);
            assert_eq!(b, [1]);
        }
        gl.client_active_texture(gl::TEXTURE3);
        assert_eq!(ints(gl, gl::CLIENT_ACTIVE_TEXTURE), gl::TEXTURE3 as i32);
        assert_eq!(gl.is_enabled(gl::TEXTURE_COORD_ARRAY), gl::FALSE);
        gl.tex_coord_pointer(2, gl::FLOAT, 12, 0x40);
        assert_eq!(gl.get_pointerv(gl::TEXTURE_COORD_ARRAY_POINTER), Some(0x40));
        gl.client_active_texture(gl::TEXTURE0);
        assert_eq!(gl.get_pointerv(gl::TEXTURE_COORD_ARRAY_POINTER), Some(0));
        assert_eq!(gl.is_enabled(gl::TEXTURE_COORD_ARRAY), gl::TRUE);
        gl.client_active_texture(gl::TEXTURE0 + 8);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        assert_eq!(ints(gl, gl::CLIENT_ACTIVE_TEXTURE), gl::TEXTURE0 as i32);
        gl.disable_client_state(gl::VERTEX_ARRAY);
        assert_eq!(gl.is_enabled(gl::VERTEX_ARRAY), gl::FALSE);
        gl.enable_client_state(gl::LIGHTING);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        assert_eq!(gl.is_enabled(gl::LIGHTING), gl::FALSE);
        assert_eq!(gl.get_pointerv(gl::LIGHTING), None);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
    })
}

#[test]
fn interleaved_arrays_set_every_array_of_their_format() {
    with_gl(|gl| {
        gl.enable_client_state(gl::EDGE_FLAG_ARRAY);
        gl.enable_client_state(gl::FOG_COORD_ARRAY);
        gl.interleaved_arrays(gl::T2F_C4UB_V3F, 0, 0x100);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(gl.is_enabled(gl::EDGE_FLAG_ARRAY), gl::FALSE);
        assert_eq!(gl.is_enabled(gl::FOG_COORD_ARRAY), gl::FALSE);
        assert_eq!(gl.is_enabled(gl::NORMAL_ARRAY), gl::FALSE);
        assert_eq!(gl.is_enabled(gl::TEXTURE_COORD_ARRAY), gl::TRUE);
        assert_eq!(gl.is_enabled(gl::COLOR_ARRAY), gl::TRUE);
        assert_eq!(gl.get_pointerv(gl::TEXTURE_COORD_ARRAY_POINTER), Some(0x100));
        assert_eq!(gl.get_pointerv(gl::COLOR_ARRAY_POINTER), Some(0x108));
        assert_eq!(gl.get_pointerv(gl::VERTEX_ARRAY_POINTER), Some(0x10C));
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_STRIDE), 24);
        assert_eq!(ints(gl, gl::COLOR_ARRAY_TYPE), gl::UNSIGNED_BYTE as i32);
        gl.interleaved_arrays(gl::T4F_C4F_N3F_V4F, 100, 0);
        assert_eq!(gl.get_pointerv(gl::NORMAL_ARRAY_POINTER), Some(32));
        assert_eq!(gl.get_pointerv(gl::VERTEX_ARRAY_POINTER), Some(44));
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_SIZE), 4);
        assert_eq!(ints(gl, gl::NORMAL_ARRAY_STRIDE), 100);
        gl.interleaved_arrays(gl::V2F, 0, 0);
        assert_eq!(gl.is_enabled(gl::COLOR_ARRAY), gl::FALSE);
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_STRIDE), 8);
    })
}

#[test]
fn draw_arrays_reads_client_arrays_and_leaves_current_values() {
    with_gl(|gl| {
        clear(gl);
        let colors: [u8; 16] = [255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255];
        gl.vertex_pointer(2, gl::FLOAT, 0, QUAD.as_ptr() as usize);
        gl.color_pointer(4, gl::UNSIGNED_BYTE, 0, colors.as_ptr() as usize);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.enable_client_state(gl::COLOR_ARRAY);
        gl.color4f(0.0, 0.0, 1.0, 1.0);
        unsafe { gl.draw_arrays(gl::QUADS, 0, 4) };
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(pixel(gl, 1, 2), [255, 0, 0, 255]);
        let mut c = [0.0f32; 4];
        gl.get_floatv(gl::CURRENT_COLOR, &mut c);
        assert_eq!(c, [0.0, 0.0, 1.0, 1.0], "glDrawArrays leaves the current colour");
        // The colour array disabled: the current colour.
        gl.disable_client_state(gl::COLOR_ARRAY);
        unsafe { gl.draw_arrays(gl::TRIANGLE_FAN, 0, 4) };
        assert_eq!(pixel(gl, 2, 1), [0, 0, 255, 255]);
        // Errors: nothing drawn.
        clear(gl);
        unsafe {
            gl.draw_arrays(gl::QUADS, 0, -1);
            assert_eq!(gl.get_error(), gl::INVALID_VALUE);
            gl.draw_arrays(0x77, 0, 4);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM);
            gl.draw_arrays(gl::QUADS, -1, 4);
            assert_eq!(gl.get_error(), gl::INVALID_VALUE);
            // A null client pointer is an error, never a dereference.
            gl.enable_client_state(gl::NORMAL_ARRAY);
            gl.draw_arrays(gl::QUADS, 0, 4);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            gl.disable_client_state(gl::NORMAL_ARRAY);
            // Inside glBegin/glEnd.
            gl.begin(gl::POINTS);
            gl.draw_arrays(gl::QUADS, 0, 4);
            gl.vertex_pointer(2, gl::FLOAT, 0, 0);
            gl.end();
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        }
        assert_eq!(vertex_state(gl).3, Some(QUAD.as_ptr() as usize));
        assert_eq!(pixel(gl, 1, 1), [0, 0, 0, 0]);
    })
}

#[test]
fn draw_elements_takes_every_index_type_and_multi_draws_draw_each_run() {
    with_gl(|gl| {
        // Vertex 4 is far away: indices choose the quad's corners.
        let v: [f32; 10] = [-1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0, 9.0, 9.0];
        let colors: [f32; 15] = [0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0];
        gl.vertex_pointer(2, gl::FLOAT, 0, v.as_ptr() as usize);
        gl.color_pointer(3, gl::FLOAT, 0, colors.as_ptr() as usize);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.enable_client_state(gl::COLOR_ARRAY);
        let bytes: [u8; 6] = [0, 1, 2, 0, 2, 3];
        let shorts: [u16; 6] = [0, 1, 2, 0, 2, 3];
        let words: [u32; 6] = [0, 1, 2, 0, 2, 3];
        for (ty, ptr) in [
            (gl::UNSIGNED_BYTE, bytes.as_ptr() as usize),
            (gl::UNSIGNED_SHORT, shorts.as_ptr() as usize),
            (gl::UNSIGNED_INT, words.as_ptr() as usize),
        ] {
            clear(gl);
            unsafe { gl.draw_elements(gl::TRIANGLES, 6, ty, ptr) };
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(pixel(gl, 0, 3), [0, 255, 0, 255], "{ty:#x}");
            assert_eq!(pixel(gl, 3, 0), [0, 255, 0, 255], "{ty:#x}");
        }
        unsafe {
            gl.draw_elements(gl::TRIANGLES, 6, gl::FLOAT, words.as_ptr() as usize);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM);
            gl.draw_range_elements(gl::TRIANGLES, 3, 0, 6, gl::UNSIGNED_INT, words.as_ptr() as usize);
            assert_eq!(gl.get_error(), gl::INVALID_VALUE);
            clear(gl);
            gl.draw_range_elements(gl::TRIANGLES, 0, 3, 3, gl::UNSIGNED_INT, words.as_ptr() as usize);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(pixel(gl, 3, 0), [0, 255, 0, 255]);
            assert_eq!(pixel(gl, 0, 3), [0, 0, 0, 0]);
            // Two runs: the lower-right and the upper-left triangles.
            clear(gl);
            let counts = [3, 3];
            let starts = [words.as_ptr() as usize, words[3..].as_ptr() as usize];
            gl.multi_draw_elements(gl::TRIANGLES, &counts, gl::UNSIGNED_INT, &starts);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(pixel(gl, 0, 3), [0, 255, 0, 255]);
            assert_eq!(pixel(gl, 3, 0), [0, 255, 0, 255]);
            // A negative count anywhere: nothing at all.
            clear(gl);
            gl.multi_draw_arrays(gl::TRIANGLES, &[0, 0], &[3, -1]);
            assert_eq!(gl.get_error(), gl::INVALID_VALUE);
            assert_eq!(pixel(gl, 3, 0), [0, 0, 0, 0]);
            gl.multi_draw_arrays(gl::TRIANGLES, &[0, 1], &[3, 3]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(pixel(gl, 3, 0), [0, 255, 0, 255]);
        }
    })
}

/// Uploads `data` into a new buffer bound to `target`.
fn buffer_with(gl: &mut Gl, target: u32, data: &[u8]) -> u32 {
    let mut name = [0];
    gl.gen_buffers(1, &mut name);
    gl.bind_buffer(target, name[0]);
    gl.buffer_data(target, data.len() as isize, Some(data), gl::STATIC_DRAW);
    name[0]
}

fn f32_bytes(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_ne_bytes()).collect()
}

#[test]
fn buffer_sources_are_recorded_at_pointer_time_and_checked_at_draw_time() {
    with_gl(|gl| {
        let vbo = buffer_with(gl, gl::ARRAY_BUFFER, &f32_bytes(&QUAD));
        gl.vertex_pointer(2, gl::FLOAT, 0, 0);
        gl.bind_buffer(gl::ARRAY_BUFFER, 0);
        assert_eq!(vertex_state(gl).4, vbo as i32, "the binding at pointer time");
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.color4f(1.0, 1.0, 0.0, 1.0);
        clear(gl);
        unsafe { gl.draw_arrays(gl::QUADS, 0, 4) };
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(pixel(gl, 2, 2), [255, 255, 0, 255]);
        // Past the buffer's end: GL_INVALID_OPERATION, nothing drawn, nothing read.
        clear(gl);
        unsafe { gl.draw_arrays(gl::QUADS, 1, 4) };
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(pixel(gl, 2, 2), [0, 0, 0, 0]);
        // A count of 2^31 − 1 is checked against the buffer before any index list is
        // built (that would be 8 GiB): an error at once.
        let started = std::time::Instant::now();
        unsafe { gl.draw_arrays(gl::TRIANGLES, 0, i32::MAX) };
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert!(started.elapsed().as_secs() < 5, "the huge draw took {:?}", started.elapsed());
        // Indices from an element buffer; one past the array's end.
        let ebo = buffer_with(gl, gl::ELEMENT_ARRAY_BUFFER, &[0, 1, 2, 3, 200]);
        assert_eq!(ints(gl, gl::ELEMENT_ARRAY_BUFFER_BINDING), ebo as i32);
        unsafe {
            gl.draw_elements(gl::QUADS, 5, gl::UNSIGNED_BYTE, 0);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            // The index list past the element buffer's end.
            gl.draw_elements(gl::QUADS, 4, gl::UNSIGNED_SHORT, 0);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            assert_eq!(pixel(gl, 2, 2), [0, 0, 0, 0]);
            gl.draw_elements(gl::QUADS, 4, gl::UNSIGNED_BYTE, 0);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(pixel(gl, 2, 2), [255, 255, 0, 255]);
        }
        // Mapped buffers in use: GL_INVALID_OPERATION; unmapped again, the draw works.
        for target in [gl::ARRAY_BUFFER, gl::ELEMENT_ARRAY_BUFFER] {
            gl.bind_buffer(gl::ARRAY_BUFFER, vbo);
            assert!(!gl.map_buffer(target, gl::READ_ONLY).is_null());
            clear(gl);
            unsafe { gl.draw_elements(gl::QUADS, 4, gl::UNSIGNED_BYTE, 0) };
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION, "{target:#x}");
            unsafe { gl.draw_arrays(gl::QUADS, 0, 4) };
            let expected = if target == gl::ARRAY_BUFFER { gl::INVALID_OPERATION } else { gl::NO_ERROR };
            assert_eq!(gl.get_error(), expected, "{target:#x}");
            gl.unmap_buffer(target);
        }
        // glBufferSubData between draws: the next draw reads the new data.
        clear(gl);
        gl.bind_buffer(gl::ARRAY_BUFFER, vbo);
        let left_half = f32_bytes(&[-1.0, -1.0, 0.0, -1.0, 0.0, 1.0, -1.0, 1.0]);
        gl.buffer_sub_data(gl::ARRAY_BUFFER, 0, left_half.len() as isize, &left_half);
        unsafe { gl.draw_arrays(gl::QUADS, 0, 4) };
        assert_eq!(pixel(gl, 0, 2), [255, 255, 0, 255]);
        assert_eq!(pixel(gl, 3, 2), [0, 0, 0, 0]);
        // Deleting the buffer detaches it from the array: binding 0, and drawing from
        // it is an error rather than a read of the offset as an address.
        gl.delete_buffers(1, &[vbo]);
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_BUFFER_BINDING), 0);
        unsafe { gl.draw_arrays(gl::QUADS, 0, 4) };
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
    })
}

#[test]
fn array_element_inside_begin_end_draws_and_sets_current_values() {
    with_gl(|gl| {
        clear(gl);
        let colors: [f32; 16] =
            [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.5];
        gl.vertex_pointer(2, gl::FLOAT, 0, QUAD.as_ptr() as usize);
        gl.color_pointer(4, gl::FLOAT, 0, colors.as_ptr() as usize);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.enable_client_state(gl::COLOR_ARRAY);
        gl.shade_model(gl::FLAT);
        unsafe {
            gl.begin(gl::TRIANGLES);
            gl.array_element(0);
            gl.array_element(1);
            gl.array_element(2);
            gl.end();
        }
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(pixel(gl, 3, 0), [0, 0, 255, 255]);
        unsafe { gl.array_element(3) };
        let mut c = [0.0f32; 4];
        gl.get_floatv(gl::CURRENT_COLOR, &mut c);
        assert_eq!(c, [1.0, 0.0, 1.0, 0.5]);
        unsafe { gl.array_element(-1) };
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
    })
}

#[test]
fn generic_attributes_store_values_and_attribute_zero_is_the_position() {
    with_gl(|gl| {
        let mut v = [0.0f32; 4];
        gl.get_vertex_attribfv(3, gl::CURRENT_VERTEX_ATTRIB, &mut v);
        assert_eq!(v, [0.0, 0.0, 0.0, 1.0]);
        gl.vertex_attrib4f(3, 1.0, 2.0, 3.0, 4.0);
        gl.get_vertex_attribfv(3, gl::CURRENT_VERTEX_ATTRIB, &mut v);
        assert_eq!(v, [1.0, 2.0, 3.0, 4.0]);
        gl.get_vertex_attribfv(0, gl::CURRENT_VERTEX_ATTRIB, &mut v);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        gl.get_vertex_attribfv(16, gl::VERTEX_ATTRIB_ARRAY_SIZE, &mut v);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        gl.get_vertex_attribfv(1, gl::VERTEX_ARRAY_SIZE, &mut v);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        gl.vertex_attrib4f(16, 0.0, 0.0, 0.0, 0.0);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        gl.enable_vertex_attrib_array(16);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        assert_eq!(ints(gl, gl::MAX_VERTEX_ATTRIBS), 16);
        // Generic array 0 gives the positions; it wins over the vertex array.
        clear(gl);
        let far: [f32; 8] = [9.0; 8];
        let shorts: [i16; 8] = [-1, -1, 1, -1, 1, 1, -1, 1];
        gl.vertex_pointer(2, gl::FLOAT, 0, far.as_ptr() as usize);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.vertex_attrib_pointer(0, 2, gl::SHORT, gl::FALSE, 0, shorts.as_ptr() as usize);
        gl.enable_vertex_attrib_array(0);
        let mut on = [0];
        gl.get_vertex_attribiv(0, gl::VERTEX_ATTRIB_ARRAY_ENABLED, &mut on);
        assert_eq!(on, [1]);
        assert_eq!(
            gl.get_vertex_attrib_pointerv(0, gl::VERTEX_ATTRIB_ARRAY_POINTER),
            Some(shorts.as_ptr() as usize)
        );
        gl.color4f(0.0, 1.0, 1.0, 1.0);
        unsafe { gl.draw_arrays(gl::QUADS, 0, 4) };
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(pixel(gl, 1, 1), [0, 255, 255, 255]);
        // Attribute 0 between glBegin and glEnd is a vertex.
        clear(gl);
        gl.begin(gl::QUADS);
        for p in QUAD.chunks(2) {
            gl.vertex_attrib4f(0, p[0], p[1], 0.0, 1.0);
        }
        gl.end();
        assert_eq!(pixel(gl, 2, 2), [0, 255, 255, 255]);
    })
}

#[test]
fn vertex_array_objects_capture_arrays_and_the_element_buffer() {
    with_gl(|gl| {
        let mut names = [0; 2];
        gl.gen_vertex_arrays(2, &mut names);
        assert!(names[0] != 0 && names[0] != names[1]);
        assert_eq!(gl.is_vertex_array(names[0]), gl::FALSE, "not an object before its first bind");
        gl.bind_vertex_array(12345);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_BINDING), 0);
        gl.vertex_pointer(3, gl::FLOAT, 0, 0x10);
        gl.bind_vertex_array(names[0]);
        assert_eq!(gl.is_vertex_array(names[0]), gl::TRUE);
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_BINDING), names[0] as i32);
        assert_eq!(vertex_state(gl), (4, gl::FLOAT as i32, 0, Some(0), 0), "a new object's initial state");
        let ebo = buffer_with(gl, gl::ELEMENT_ARRAY_BUFFER, &[0, 1, 2, 3]);
        // ARB_vertex_array_object: no client arrays in an object other than 0.
        gl.vertex_pointer(2, gl::FLOAT, 0, QUAD.as_ptr() as usize);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(vertex_state(gl).3, Some(0));
        let vbo = buffer_with(gl, gl::ARRAY_BUFFER, &f32_bytes(&QUAD));
        gl.vertex_pointer(2, gl::FLOAT, 0, 0);
        gl.bind_buffer(gl::ARRAY_BUFFER, 0);
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_BUFFER_BINDING), vbo as i32);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.bind_vertex_array(names[1]);
        assert_eq!(ints(gl, gl::ELEMENT_ARRAY_BUFFER_BINDING), 0);
        assert_eq!(gl.is_enabled(gl::VERTEX_ARRAY), gl::FALSE);
        gl.bind_vertex_array(0);
        assert_eq!(vertex_state(gl).3, Some(0x10), "the default object kept its arrays");
        gl.bind_vertex_array(names[0]);
        assert_eq!(ints(gl, gl::ELEMENT_ARRAY_BUFFER_BINDING), ebo as i32);
        clear(gl);
        gl.color4f(1.0, 0.0, 0.0, 1.0);
        unsafe { gl.draw_elements(gl::QUADS, 4, gl::UNSIGNED_BYTE, 0) };
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(pixel(gl, 1, 2), [255, 0, 0, 255]);
        // glPushClientAttrib saves the binding and the arrays.
        gl.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
        gl.bind_vertex_array(0);
        gl.vertex_pointer(4, gl::DOUBLE, 64, 0x20);
        gl.pop_client_attrib();
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_BINDING), names[0] as i32);
        assert_eq!(vertex_state(gl).4, vbo as i32);
        // Only the bound object's state was restored: the default object keeps the change.
        gl.bind_vertex_array(0);
        assert_eq!(vertex_state(gl).3, Some(0x20));
        gl.bind_vertex_array(names[0]);
        // Deleting the bound object binds 0; the name is gone.
        gl.delete_vertex_arrays(2, &[names[0], 0]);
        assert_eq!(ints(gl, gl::VERTEX_ARRAY_BINDING), 0);
        assert_eq!(gl.is_vertex_array(names[0]), gl::FALSE);
        gl.bind_vertex_array(names[0]);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        gl.gen_vertex_arrays(-1, &mut names);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
    })
}

#[test]
fn client_attrib_stack_restores_arrays_without_a_vertex_array_object() {
    with_gl(|gl| {
        gl.color_pointer(3, gl::UNSIGNED_BYTE, 4, 0x30);
        gl.enable_client_state(gl::COLOR_ARRAY);
        gl.client_active_texture(gl::TEXTURE2);
        gl.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
        gl.color_pointer(4, gl::FLOAT, 0, 0x99);
        gl.disable_client_state(gl::COLOR_ARRAY);
        gl.client_active_texture(gl::TEXTURE0);
        gl.pop_client_attrib();
        assert_eq!(gl.get_pointerv(gl::COLOR_ARRAY_POINTER), Some(0x30));
        assert_eq!(ints(gl, gl::COLOR_ARRAY_SIZE), 3);
        assert_eq!(gl.is_enabled(gl::COLOR_ARRAY), gl::TRUE);
        assert_eq!(ints(gl, gl::CLIENT_ACTIVE_TEXTURE), gl::TEXTURE2 as i32);
        // The pixel store group alone leaves the arrays.
        gl.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
        gl.color_pointer(4, gl::FLOAT, 0, 0x99);
        gl.pop_client_attrib();
        assert_eq!(gl.get_pointerv(gl::COLOR_ARRAY_POINTER), Some(0x99));
    })
}

/// The whole framebuffer as RGBA bytes.
fn image(gl: &mut Gl, size: i32) -> Vec<u8> {
    let mut p = vec![0u8; (size * size * 4) as usize];
    gl.read_pixels(0, 0, size, size, gl::RGBA, gl::UNSIGNED_BYTE, &mut p);
    p
}

/// The post-transform cache of indexed draws changes no pixel: `glDrawElements` over a
/// mesh whose vertices repeat draws what `glDrawArrays` draws over the same vertices
/// written out one by one, in every mode, lit or not, clipped or not, flat or smooth.
#[test]
fn indexed_draws_through_the_vertex_cache_match_the_expanded_arrays() {
    let ctx = Context::builder(32, 32).build().unwrap();
    ctx.with(|gl| {
        // A 6×6 grid of vertices over [-1.3, 1.3]² (partly outside the view: clipped),
        // wavy in z, each with its own colour and normal.
        let mut positions = Vec::new();
        let mut colors = Vec::new();
        let mut normals = Vec::new();
        for j in 0..6 {
            for i in 0..6 {
                let (x, y) = (-1.3 + 0.52 * i as f32, -1.3 + 0.52 * j as f32);
                positions.extend([x, y, -2.5 + 0.3 * (x * 3.0).sin()]);
                colors.extend([(i * 40) as u8, (j * 40) as u8, ((i + j) * 20) as u8, 255]);
                normals.extend([0.3 * x, 0.2 * y, 1.0]);
            }
        }
        let mut indices: Vec<u32> = Vec::new();
        for j in 0..5 {
            for i in 0..5 {
                let a = j * 6 + i;
                indices.extend([a, a + 1, a + 7, a, a + 7, a + 6]);
            }
        }
        gl.matrix_mode(gl::PROJECTION);
        gl.frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
        gl.matrix_mode(gl::MODELVIEW);
        let light = [0.5f32, 1.0, 2.0, 0.0];
        gl.lightfv(gl::LIGHT0, gl::POSITION, &light);
        gl.enable(gl::LIGHT0);
        gl.enable(gl::COLOR_MATERIAL);
        gl.enable(gl::DEPTH_TEST);
        gl.enable_client_state(gl::VERTEX_ARRAY);
        gl.enable_client_state(gl::COLOR_ARRAY);
        gl.enable_client_state(gl::NORMAL_ARRAY);
        let modes = [
            gl::TRIANGLES,
            gl::TRIANGLE_STRIP,
            gl::TRIANGLE_FAN,
            gl::QUADS,
            gl::LINES,
            gl::LINE_LOOP,
            gl::POINTS,
            gl::POLYGON,
        ];
        for lit in [false, true] {
            for flat in [false, true] {
                for mode in modes {
                    if lit {
                        gl.enable(gl::LIGHTING);
                    } else {
                        gl.disable(gl::LIGHTING);
                    }
                    gl.shade_model(if flat { gl::FLAT } else { gl::SMOOTH });
                    let draw = |gl: &mut Gl, expanded: bool| {
                        gl.clear_color(0.1, 0.1, 0.1, 1.0);
                        gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
                        let expand = |v: &[f32], n: usize| -> Vec<f32> {
                            indices.iter().flat_map(|&i| v[i as usize * n..][..n].to_vec()).collect()
                        };
                        let ex_pos = expand(&positions, 3);
                        let ex_norm = expand(&normals, 3);
                        let ex_col: Vec<u8> =
                            indices.iter().flat_map(|&i| colors[i as usize * 4..][..4].to_vec()).collect();
                        if expanded {
                            gl.vertex_pointer(3, gl::FLOAT, 0, ex_pos.as_ptr() as usize);
                            gl.normal_pointer(gl::FLOAT, 0, ex_norm.as_ptr() as usize);
                            gl.color_pointer(4, gl::UNSIGNED_BYTE, 0, ex_col.as_ptr() as usize);
                            unsafe { gl.draw_arrays(mode, 0, indices.len() as i32) };
                        } else {
                            gl.vertex_pointer(3, gl::FLOAT, 0, positions.as_ptr() as usize);
                            gl.normal_pointer(gl::FLOAT, 0, normals.as_ptr() as usize);
                            gl.color_pointer(4, gl::UNSIGNED_BYTE, 0, colors.as_ptr() as usize);
                            let n = indices.len() as i32;
                            unsafe { gl.draw_elements(mode, n, gl::UNSIGNED_INT, indices.as_ptr() as usize) };
                        }
                        assert_eq!(gl.get_error(), gl::NO_ERROR);
                        image(gl, 32)
                    };
                    let expanded = draw(gl, true);
                    let cached = draw(gl, false);
                    assert!(
                        expanded.chunks(4).any(|p| p != [25, 25, 25, 255]),
                        "mode {mode:#x} drew nothing"
                    );
                    assert!(expanded == cached, "mode {mode:#x}, lit {lit}, flat {flat}");
                }
            }
        }
    })
    .unwrap();
}
