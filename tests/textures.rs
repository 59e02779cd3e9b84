//! Texture objects, images, parameters and environments (GL 2.1 §3.8, §6.1.3–§6.1.4):
//! names and bindings, image specification through the unpack path and read back with
//! `glGetTexImage`, the level queries, proxies, the parameters and the texture
//! environment, with the spec's errors and no change on error.

use minigl::{Context, Gl, gl};

fn context() -> Context {
    Context::builder(8, 8).build().unwrap()
}

fn int(gl: &mut Gl, pname: u32) -> i32 {
    let mut v = [0];
    gl.get_integerv(pname, &mut v);
    v[0]
}

fn level_param(gl: &mut Gl, target: u32, level: i32, pname: u32) -> i32 {
    let mut v = [-7];
    gl.get_tex_level_parameteriv(target, level, pname, &mut v);
    v[0]
}

fn tex_param(gl: &mut Gl, target: u32, pname: u32) -> i32 {
    let mut v = [-7];
    gl.get_tex_parameteriv(target, pname, &mut v);
    v[0]
}

fn error(gl: &mut Gl) -> u32 {
    gl.get_error()
}

/// A 2×2 RGBA image: red, green / blue, white (bottom row first).
const QUAD: [u8; 16] = [255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 64, 255, 255, 255, 255];

#[test]
fn names_bindings_and_deletion() {
    context()
        .with(|gl| {
            let mut names = [0; 3];
            gl.gen_textures(3, &mut names);
            assert!(names.iter().all(|&n| n != 0) && names[0] != names[1]);
            // A generated name is a texture only once bound.
            assert_eq!(gl.is_texture(names[0]), 0);
            gl.bind_texture(gl::TEXTURE_2D, names[0]);
            assert_eq!(gl.is_texture(names[0]), 1);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_2D), names[0] as i32);
            // Its target is fixed at the first bind.
            gl.bind_texture(gl::TEXTURE_3D, names[0]);
            assert_eq!(error(gl), gl::INVALID_OPERATION);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_3D), 0);
            gl.bind_texture(0x84F5, names[1]);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            // Each unit has its own bindings.
            gl.active_texture(gl::TEXTURE0 + 2);
            assert_eq!(int(gl, gl::ACTIVE_TEXTURE), (gl::TEXTURE0 + 2) as i32);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_2D), 0);
            gl.bind_texture(gl::TEXTURE_CUBE_MAP, names[1]);
            gl.active_texture(gl::TEXTURE0 + 8);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            assert_eq!(int(gl, gl::ACTIVE_TEXTURE), (gl::TEXTURE0 + 2) as i32);
            gl.active_texture(gl::TEXTURE0);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_2D), names[0] as i32);
            // Deleting unbinds it from every unit here; 0 and unknown names are ignored.
            gl.delete_textures(3, &[names[0], 0, 9999]);
            assert_eq!(error(gl), gl::NO_ERROR);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_2D), 0);
            assert_eq!(gl.is_texture(names[0]), 0);
            gl.active_texture(gl::TEXTURE2);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_CUBE_MAP), names[1] as i32);
            gl.delete_textures(1, &[names[1]]);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_CUBE_MAP), 0);
            gl.gen_textures(-1, &mut names);
            assert_eq!(error(gl), gl::INVALID_VALUE);
            assert_eq!(int(gl, gl::MAX_TEXTURE_UNITS), 8);
            assert_eq!(int(gl, gl::MAX_TEXTURE_SIZE), 16384);
            assert_eq!(int(gl, gl::MAX_3D_TEXTURE_SIZE), 2048);
        })
        .unwrap();
}

#[test]
fn an_image_reads_back_as_it_was_given_and_in_other_formats() {
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_2D, 5);
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA8 as i32,
                2,
                2,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&QUAD),
            );
            assert_eq!(error(gl), gl::NO_ERROR);
            let mut out = [0u8; 16];
            gl.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
            assert_eq!(out, QUAD);
            // BGRA bytes out; and the sizes.
            let mut bgra = [0u8; 16];
            gl.get_tex_image(gl::TEXTURE_2D, 0, gl::BGRA, gl::UNSIGNED_BYTE, &mut bgra);
            assert_eq!(&bgra[..4], &[0, 0, 255, 255]);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 2);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_HEIGHT), 2);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT), gl::RGBA8 as i32);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_ALPHA_SIZE), 8);
            // A level with no image: zeros, internal format 1.
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_WIDTH), 0);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_INTERNAL_FORMAT), 1);

            // LUMINANCE from RGB data keeps red as L (table 3.15); read back as RGBA it
            // is (L, 0, 0, 1) (table 6.1), as LUMINANCE it is L.
            let rgb: [u8; 6] = [10, 20, 30, 200, 100, 50];
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                1,
                gl::LUMINANCE as i32,
                2,
                1,
                0,
                gl::RGB,
                gl::UNSIGNED_BYTE,
                Some(&rgb),
            );
            let mut rgba = [0u8; 8];
            gl.get_tex_image(gl::TEXTURE_2D, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut rgba);
            assert_eq!(rgba, [10, 0, 0, 255, 200, 0, 0, 255]);
            let mut l = [0u8; 2];
            gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
            gl.get_tex_image(gl::TEXTURE_2D, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE, &mut l);
            assert_eq!(l, [10, 200]);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_LUMINANCE_SIZE), 8);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_RED_SIZE), 0);

            // ALPHA and INTENSITY; a packed source type; the pixel transfer applies.
            let packed: [u16; 1] = [(31 << 11) | 16]; // 5-6-5: red 1, green 0, blue 16/31
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                2,
                gl::RGB as i32,
                1,
                1,
                0,
                gl::RGB,
                gl::UNSIGNED_SHORT_5_6_5,
                Some(bytemuck::cast_slice(&packed)),
            );
            gl.get_tex_image(gl::TEXTURE_2D, 2, gl::RGBA, gl::UNSIGNED_BYTE, &mut rgba[..4]);
            assert_eq!(&rgba[..4], &[255, 0, 132, 255]);
            gl.pixel_transferf(gl::RED_SCALE, 0.5);
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                3,
                gl::INTENSITY as i32,
                1,
                1,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&QUAD[..4]),
            );
            gl.pixel_transferf(gl::RED_SCALE, 1.0);
            let mut i = [0u8; 4];
            gl.get_tex_image(gl::TEXTURE_2D, 3, gl::RGBA, gl::UNSIGNED_BYTE, &mut i);
            assert_eq!(i, [128, 0, 0, 255]);
            assert_eq!(error(gl), gl::NO_ERROR);
        })
        .unwrap();
}

#[test]
fn image_errors_change_nothing() {
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_2D, 1);
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA as i32,
                2,
                2,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&QUAD),
            );
            let unchanged = |gl: &mut Gl, what: &str| {
                assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 2, "{what}");
                assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT), gl::RGBA as i32);
            };
            let data = [0u8; 64];
            type Case = (u32, i32, i32, i32, i32, i32, u32, u32, u32);
            let cases: [Case; 10] = [
                (gl::TEXTURE_3D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, gl::INVALID_ENUM),
                (
                    gl::TEXTURE_2D,
                    -1,
                    gl::RGBA as i32,
                    4,
                    4,
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    gl::INVALID_VALUE,
                ),
                (
                    gl::TEXTURE_2D,
                    15,
                    gl::RGBA as i32,
                    1,
                    1,
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    gl::INVALID_VALUE,
                ),
                (gl::TEXTURE_2D, 0, 5, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, gl::INVALID_VALUE),
                (
                    gl::TEXTURE_2D,
                    0,
                    gl::RGBA as i32,
                    -4,
                    4,
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    gl::INVALID_VALUE,
                ),
                (gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 2, gl::RGBA, gl::UNSIGNED_BYTE, gl::INVALID_VALUE),
                (
                    gl::TEXTURE_2D,
                    0,
                    gl::RGBA as i32,
                    20000,
                    1,
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    gl::INVALID_VALUE,
                ),
                (
                    gl::TEXTURE_2D,
                    0,
                    gl::RGBA as i32,
                    4,
                    4,
                    0,
                    gl::DEPTH_COMPONENT,
                    gl::FLOAT,
                    gl::INVALID_OPERATION,
                ),
                (
                    gl::TEXTURE_2D,
                    0,
                    gl::RGBA as i32,
                    4,
                    4,
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_SHORT_5_6_5,
                    gl::INVALID_OPERATION,
                ),
                (
                    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
                    0,
                    gl::RGBA as i32,
                    4,
                    2,
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    gl::INVALID_VALUE,
                ),
            ];
            for (target, level, internal, w, h, border, format, type_, expected) in cases {
                gl.tex_image_2d(target, level, internal, w, h, border, format, type_, Some(&data));
                let what = format!("{target:#X} level {level} {internal:#X} {w}×{h} border {border}");
                assert_eq!(error(gl), expected, "{what}");
                unchanged(gl, &what);
            }
            // Too little client data for the unpack extent.
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA as i32,
                4,
                4,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&data[..63]),
            );
            assert_eq!(error(gl), gl::INVALID_OPERATION);
            unchanged(gl, "short data");
            // A border texel on each side counts in the size.
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                1,
                gl::RGBA as i32,
                3,
                4,
                1,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&data[..48]),
            );
            assert_eq!(error(gl), gl::NO_ERROR);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_BORDER), 1);
        })
        .unwrap();
}

#[test]
fn proxies_report_what_would_fit() {
    context()
        .with(|gl| {
            gl.tex_image_2d(
                gl::PROXY_TEXTURE_2D,
                0,
                gl::RGB as i32,
                64,
                32,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                None,
            );
            assert_eq!(level_param(gl, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 64);
            assert_eq!(level_param(gl, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT), gl::RGB as i32);
            // Too large: no error for a proxy, its state all zero.
            gl.tex_image_2d(
                gl::PROXY_TEXTURE_2D,
                0,
                gl::RGB as i32,
                1 << 15,
                32,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                None,
            );
            assert_eq!(error(gl), gl::NO_ERROR);
            assert_eq!(level_param(gl, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 0);
            gl.tex_image_3d(
                gl::PROXY_TEXTURE_3D,
                0,
                gl::RGBA as i32,
                [4096, 1, 1],
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                None,
            );
            assert_eq!(level_param(gl, gl::PROXY_TEXTURE_3D, 0, gl::TEXTURE_WIDTH), 0);
            gl.tex_image_3d(
                gl::PROXY_TEXTURE_3D,
                0,
                gl::RGBA as i32,
                [2048, 1, 3],
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                None,
            );
            assert_eq!(level_param(gl, gl::PROXY_TEXTURE_3D, 0, gl::TEXTURE_DEPTH), 3);
            // Nothing reached the real target.
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 0);
            assert_eq!(error(gl), gl::NO_ERROR);
        })
        .unwrap();
}

#[test]
fn sub_images_replace_a_region_inside_the_image() {
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_2D, 1);
            let zeros = [0u8; 4 * 3 * 4];
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA as i32,
                4,
                3,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&zeros),
            );
            gl.tex_sub_image_2d(gl::TEXTURE_2D, 0, 1, 1, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &QUAD);
            assert_eq!(error(gl), gl::NO_ERROR);
            let mut out = [0u8; 48];
            gl.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
            let texel = |i: usize, j: usize| &out[(j * 4 + i) * 4..][..4];
            assert_eq!(texel(1, 1), &QUAD[..4]);
            assert_eq!(texel(2, 2), &QUAD[12..]);
            assert_eq!(texel(0, 0), &[0; 4]);
            assert_eq!(texel(3, 1), &[0; 4]);
            // Past the edge, or a level with no image.
            gl.tex_sub_image_2d(gl::TEXTURE_2D, 0, 3, 1, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &QUAD);
            assert_eq!(error(gl), gl::INVALID_VALUE);
            gl.tex_sub_image_2d(gl::TEXTURE_2D, 0, -1, 0, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &QUAD);
            assert_eq!(error(gl), gl::INVALID_VALUE);
            gl.tex_sub_image_2d(gl::TEXTURE_2D, 1, 0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &QUAD);
            assert_eq!(error(gl), gl::INVALID_OPERATION);
            let mut again = [0u8; 48];
            gl.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut again);
            assert_eq!(again, out);
        })
        .unwrap();
}

#[test]
fn three_d_images_use_image_height_and_skip_images() {
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_3D, 3);
            // Source: 3 images of 2 rows (IMAGE_HEIGHT 2) of 1 RGBA texel; skip the first.
            let source: Vec<u8> = (0..3 * 2 * 4).map(|i| i as u8).collect();
            gl.pixel_storei(gl::UNPACK_IMAGE_HEIGHT, 2);
            gl.pixel_storei(gl::UNPACK_SKIP_IMAGES, 1);
            gl.tex_image_3d(
                gl::TEXTURE_3D,
                0,
                gl::RGBA as i32,
                [1, 1, 2],
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&source),
            );
            assert_eq!(error(gl), gl::NO_ERROR);
            gl.pixel_storei(gl::UNPACK_IMAGE_HEIGHT, 0);
            gl.pixel_storei(gl::UNPACK_SKIP_IMAGES, 0);
            let mut out = [0u8; 8];
            gl.get_tex_image(gl::TEXTURE_3D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
            assert_eq!(out, [8, 9, 10, 11, 16, 17, 18, 19]);
            assert_eq!(level_param(gl, gl::TEXTURE_3D, 0, gl::TEXTURE_DEPTH), 2);
        })
        .unwrap();
}

#[test]
fn depth_textures() {
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_2D, 4);
            let depths: [f32; 2] = [0.25, 1.0];
            let bytes: &[u8] = bytemuck::cast_slice(&depths);
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::DEPTH_COMPONENT24 as i32,
                2,
                1,
                0,
                gl::DEPTH_COMPONENT,
                gl::FLOAT,
                Some(bytes),
            );
            assert_eq!(error(gl), gl::NO_ERROR);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_DEPTH_SIZE), 24);
            let mut out = [0f32; 2];
            gl.get_tex_image(
                gl::TEXTURE_2D,
                0,
                gl::DEPTH_COMPONENT,
                gl::FLOAT,
                bytemuck::cast_slice_mut(&mut out),
            );
            assert_eq!(out, depths);
            // Colour data for a depth texture, and depth textures in 3D, are errors.
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::DEPTH_COMPONENT as i32,
                1,
                1,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&QUAD),
            );
            assert_eq!(error(gl), gl::INVALID_OPERATION);
            gl.bind_texture(gl::TEXTURE_3D, 5);
            gl.tex_image_3d(
                gl::TEXTURE_3D,
                0,
                gl::DEPTH_COMPONENT as i32,
                [1, 1, 1],
                0,
                gl::DEPTH_COMPONENT,
                gl::FLOAT,
                Some(bytes),
            );
            assert_eq!(error(gl), gl::INVALID_OPERATION);
            // Compare mode and function.
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_COMPARE_FUNC), gl::LEQUAL as i32);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_MODE, gl::COMPARE_R_TO_TEXTURE as i32);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::DEPTH_TEXTURE_MODE, gl::ALPHA as i32);
            assert_eq!(
                tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_COMPARE_MODE),
                gl::COMPARE_R_TO_TEXTURE as i32
            );
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::DEPTH_TEXTURE_MODE), gl::ALPHA as i32);
        })
        .unwrap();
}

#[test]
fn parameters_with_their_defaults_and_errors() {
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_2D, 7);
            assert_eq!(
                tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER),
                gl::NEAREST_MIPMAP_LINEAR as i32
            );
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER), gl::LINEAR as i32);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_WRAP_T), gl::REPEAT as i32);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL), 1000);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_NEAREST as i32);
            gl.tex_parameterf(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::MIRRORED_REPEAT as f32);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, 2);
            gl.tex_parameterf(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD, -2.5);
            assert_eq!(error(gl), gl::NO_ERROR);
            assert_eq!(
                tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER),
                gl::LINEAR_MIPMAP_NEAREST as i32
            );
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_WRAP_S), gl::MIRRORED_REPEAT as i32);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL), 2);
            let mut lod = [0.0f32];
            gl.get_tex_parameterfv(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD, &mut lod);
            assert_eq!(lod, [-2.5]);
            // Integer colours map onto [-1, 1], clamped to [0, 1]; read back as floats.
            gl.tex_parameteriv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[i32::MAX, 0, -5, i32::MAX]);
            let mut border = [0.0f32; 4];
            gl.get_tex_parameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &mut border);
            // (0 is (2·0 + 1) / (2³² − 1) by table 2.9, just above zero.)
            assert_eq!([border[0], border[2], border[3]], [1.0, 0.0, 1.0]);
            assert!(border[1] > 0.0 && border[1] < 1e-9);
            // Errors: a mipmap filter for magnification, a bad wrap, a scalar colour,
            // a negative level, an unknown name, a bad target. Nothing changes.
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::LINEAR as i32);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            gl.tex_parameterf(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, 0.5);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, -1);
            assert_eq!(error(gl), gl::INVALID_VALUE);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::FOG_MODE, 0);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            gl.tex_parameteri(gl::PROXY_TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER), gl::LINEAR as i32);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_WRAP_S), gl::MIRRORED_REPEAT as i32);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL), 2);
            // Parameters belong to the object: another texture has the defaults.
            gl.bind_texture(gl::TEXTURE_2D, 8);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_WRAP_S), gl::REPEAT as i32);
            gl.bind_texture(gl::TEXTURE_2D, 7);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_WRAP_S), gl::MIRRORED_REPEAT as i32);
        })
        .unwrap();
}

#[test]
fn the_environment_of_each_unit() {
    context()
        .with(|gl| {
            let mode = |gl: &mut Gl| {
                let mut v = [0];
                gl.get_tex_enviv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &mut v);
                v[0] as u32
            };
            assert_eq!(mode(gl), gl::MODULATE);
            gl.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::DECAL as i32);
            gl.tex_envfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.25, 2.0, -1.0, 1.0]);
            gl.active_texture(gl::TEXTURE1);
            assert_eq!(mode(gl), gl::MODULATE);
            gl.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32);
            gl.tex_envi(gl::TEXTURE_ENV, gl::COMBINE_RGB, gl::DOT3_RGB as i32);
            gl.tex_envi(gl::TEXTURE_ENV, gl::SOURCE1_RGB, gl::CONSTANT as i32);
            gl.tex_envi(gl::TEXTURE_ENV, gl::OPERAND2_ALPHA, gl::ONE_MINUS_SRC_ALPHA as i32);
            gl.tex_envf(gl::TEXTURE_ENV, gl::RGB_SCALE, 4.0);
            gl.tex_envf(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 1.5);
            assert_eq!(error(gl), gl::NO_ERROR);
            let mut v = [0];
            gl.get_tex_enviv(gl::TEXTURE_ENV, gl::SOURCE1_RGB, &mut v);
            assert_eq!(v[0] as u32, gl::CONSTANT);
            gl.get_tex_enviv(gl::TEXTURE_ENV, gl::OPERAND2_ALPHA, &mut v);
            assert_eq!(v[0] as u32, gl::ONE_MINUS_SRC_ALPHA);
            // Errors: DOT3 for alpha, a colour operand for alpha, scale 3, bad names.
            gl.tex_envi(gl::TEXTURE_ENV, gl::COMBINE_ALPHA, gl::DOT3_RGBA as i32);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            gl.tex_envi(gl::TEXTURE_ENV, gl::OPERAND0_ALPHA, gl::SRC_COLOR as i32);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            gl.tex_envf(gl::TEXTURE_ENV, gl::RGB_SCALE, 3.0);
            assert_eq!(error(gl), gl::INVALID_VALUE);
            gl.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::ONE as i32);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            gl.tex_envi(gl::TEXTURE_2D, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            assert_eq!(error(gl), gl::INVALID_ENUM);
            let mut scale = [0.0f32];
            gl.get_tex_envfv(gl::TEXTURE_ENV, gl::RGB_SCALE, &mut scale);
            assert_eq!(scale, [4.0]);
            assert_eq!(mode(gl), gl::COMBINE);
            gl.active_texture(gl::TEXTURE0);
            assert_eq!(mode(gl), gl::DECAL);
            let mut color = [0.0f32; 4];
            gl.get_tex_envfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &mut color);
            assert_eq!(color, [0.25, 1.0, 0.0, 1.0]);
        })
        .unwrap();
}

#[test]
fn textures_are_shared_in_a_share_group() {
    let a = context();
    let b = Context::builder(8, 8).share_with(&a).build().unwrap();
    let c = context();
    a.with(|gl| {
        gl.bind_texture(gl::TEXTURE_2D, 11);
        gl.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            2,
            2,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&QUAD),
        );
    })
    .unwrap();
    b.with(|gl| {
        assert_eq!(gl.is_texture(11), 1);
        gl.bind_texture(gl::TEXTURE_2D, 11);
        let mut out = [0u8; 16];
        gl.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(out, QUAD);
        // The default texture is the context's own.
        gl.bind_texture(gl::TEXTURE_2D, 0);
        assert_eq!(level_param(gl, gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 0);
    })
    .unwrap();
    c.with(|gl| assert_eq!(gl.is_texture(11), 0)).unwrap();
}

#[test]
fn images_from_the_pixel_unpack_buffer() {
    context()
        .with(|gl| {
            gl.bind_buffer(gl::PIXEL_UNPACK_BUFFER, 1);
            let mut data = vec![0u8; 4];
            data.extend_from_slice(&QUAD);
            gl.buffer_data(gl::PIXEL_UNPACK_BUFFER, data.len() as isize, Some(&data), gl::STATIC_DRAW);
            gl.bind_texture(gl::TEXTURE_2D, 2);
            // SAFETY: with an unpack buffer bound the pointer is an offset into it.
            unsafe {
                gl.tex_image_raw(
                    2,
                    gl::TEXTURE_2D,
                    0,
                    gl::RGBA as i32,
                    [2, 2, 1],
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    4 as *const _,
                );
            }
            assert_eq!(error(gl), gl::NO_ERROR);
            // Past the end of the buffer.
            // SAFETY: as above.
            unsafe {
                gl.tex_image_raw(
                    2,
                    gl::TEXTURE_2D,
                    1,
                    gl::RGBA as i32,
                    [2, 2, 1],
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    8 as *const _,
                );
            }
            assert_eq!(error(gl), gl::INVALID_OPERATION);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_WIDTH), 0);
            gl.bind_buffer(gl::PIXEL_UNPACK_BUFFER, 0);
            let mut out = [0u8; 16];
            gl.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
            assert_eq!(out, QUAD);
        })
        .unwrap();
}

#[test]
fn the_texture_attribute_group() {
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_2D, 1);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP as i32);
            gl.active_texture(gl::TEXTURE1);
            gl.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::ADD as i32);
            gl.push_attrib(gl::TEXTURE_BIT);
            // Change the active unit, its environment, a binding and the bound
            // object's parameters; delete another bound texture.
            gl.active_texture(gl::TEXTURE0);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::REPEAT as i32);
            gl.bind_texture(gl::TEXTURE_2D, 2);
            gl.active_texture(gl::TEXTURE1);
            gl.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            gl.bind_texture(gl::TEXTURE_3D, 3);
            gl.delete_textures(1, &[3]);
            gl.bind_texture(gl::TEXTURE_1D, 4);
            gl.pop_attrib();
            assert_eq!(error(gl), gl::NO_ERROR);
            assert_eq!(int(gl, gl::ACTIVE_TEXTURE), gl::TEXTURE1 as i32);
            let mut mode = [0];
            gl.get_tex_enviv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &mut mode);
            assert_eq!(mode[0], gl::ADD as i32);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_1D), 0);
            gl.active_texture(gl::TEXTURE0);
            assert_eq!(int(gl, gl::TEXTURE_BINDING_2D), 1);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_WRAP_S), gl::CLAMP as i32);
            // Texture 2 was not bound at the push: its parameters stay as they are.
            gl.bind_texture(gl::TEXTURE_2D, 2);
            assert_eq!(tex_param(gl, gl::TEXTURE_2D, gl::TEXTURE_WRAP_S), gl::REPEAT as i32);
        })
        .unwrap();
}

#[test]
fn copies_from_the_framebuffer() {
    let ctx = Context::builder(8, 8).depth_bits(24).build().unwrap();
    ctx.with(|gl| {
        gl.clear_color(1.0, 0.0, 0.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
        gl.enable(gl::SCISSOR_TEST);
        gl.scissor(2, 3, 1, 1);
        gl.clear_color(0.0, 0.0, 1.0, 0.5);
        gl.clear_depth(0.25);
        gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        gl.disable(gl::SCISSOR_TEST);
        gl.bind_texture(gl::TEXTURE_2D, 1);
        // A 2×2 copy from (1, 3): its second texel is the blue pixel at (2, 3).
        gl.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 1, 3, 2, 2, 0);
        assert_eq!(error(gl), gl::NO_ERROR);
        let mut out = [0u8; 16];
        gl.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(&out[..8], &[255, 0, 0, 255, 0, 0, 255, 128]);
        // Outside the window: zero here (undefined by GL).
        gl.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 1, 7, 7, 2, 1);
        gl.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(&out[8..], &[255, 0, 0, 255, 0, 0, 0, 0]);
        // Into luminance: red is L.
        gl.copy_tex_image_1d(gl::TEXTURE_1D, 0, gl::LUMINANCE, 2, 3, 2, 0);
        let mut rgba = [0u8; 8];
        gl.bind_texture(gl::TEXTURE_1D, 2);
        gl.copy_tex_image_1d(gl::TEXTURE_1D, 0, gl::LUMINANCE, 1, 3, 2, 0);
        gl.get_tex_image(gl::TEXTURE_1D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut rgba);
        assert_eq!(rgba, [255, 0, 0, 255, 0, 0, 0, 255]);
        // A depth texture from the depth buffer.
        gl.bind_texture(gl::TEXTURE_2D, 3);
        gl.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, 2, 3, 1, 1, 0);
        let mut depth = [0f32];
        gl.get_tex_image(
            gl::TEXTURE_2D,
            0,
            gl::DEPTH_COMPONENT,
            gl::FLOAT,
            bytemuck::cast_slice_mut(&mut depth),
        );
        assert!((depth[0] - 0.25).abs() < 1e-6, "{depth:?}");
        // Errors: a proxy, a bad border, a level without an image, past the edge.
        gl.copy_tex_image_2d(gl::PROXY_TEXTURE_2D, 0, gl::RGBA, 0, 0, 2, 2, 0);
        assert_eq!(error(gl), gl::INVALID_ENUM);
        gl.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, 2, 2, 3);
        assert_eq!(error(gl), gl::INVALID_VALUE);
        gl.bind_texture(gl::TEXTURE_2D, 1);
        gl.copy_tex_sub_image_2d(gl::TEXTURE_2D, 1, 0, 0, 0, 0, 1, 1);
        assert_eq!(error(gl), gl::INVALID_OPERATION);
        gl.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2);
        assert_eq!(error(gl), gl::INVALID_VALUE);
    })
    .unwrap();
    // Without a depth buffer a depth copy is GL_INVALID_OPERATION.
    context()
        .with(|gl| {
            gl.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, 0, 0, 1, 1, 0);
            assert_eq!(error(gl), gl::INVALID_OPERATION);
        })
        .unwrap();
}

#[test]
fn mipmaps_are_box_filtered_down_to_one_texel() {
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_2D, 1);
            // 4×2: the 2×1 level averages 2×2 blocks, the 1×1 level the two of those.
            let texels: Vec<u8> = (0..8u8).flat_map(|i| [i * 30, 255 - i * 30, 10, 255]).collect();
            gl.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA as i32,
                4,
                2,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&texels),
            );
            gl.generate_mipmap(gl::TEXTURE_2D);
            assert_eq!(error(gl), gl::NO_ERROR);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_WIDTH), 2);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_HEIGHT), 1);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 2, gl::TEXTURE_WIDTH), 1);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 3, gl::TEXTURE_WIDTH), 0);
            let mut level1 = [0u8; 8];
            gl.get_tex_image(gl::TEXTURE_2D, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut level1);
            // Red of texels 0, 1, 4, 5: 0, 30, 120, 150 → 75.
            assert_eq!(level1, [75, 180, 10, 255, 135, 120, 10, 255]);
            let mut level2 = [0u8; 4];
            gl.get_tex_image(gl::TEXTURE_2D, 2, gl::RGBA, gl::UNSIGNED_BYTE, &mut level2);
            assert_eq!(level2, [105, 150, 10, 255]);
            // GL_GENERATE_MIPMAP follows changes of the base level.
            gl.tex_parameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
            gl.tex_sub_image_2d(
                gl::TEXTURE_2D,
                0,
                0,
                0,
                1,
                1,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                &[255, 255, 10, 255],
            );
            gl.get_tex_image(gl::TEXTURE_2D, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut level1);
            assert_eq!(&level1[..4], &[139, 180, 10, 255]);
            // A cube map needs six equal faces; a bad target is an enum error.
            gl.bind_texture(gl::TEXTURE_CUBE_MAP, 2);
            gl.tex_image_2d(
                gl::TEXTURE_CUBE_MAP_POSITIVE_X,
                0,
                gl::RGBA as i32,
                2,
                2,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                None,
            );
            gl.generate_mipmap(gl::TEXTURE_CUBE_MAP);
            assert_eq!(error(gl), gl::INVALID_OPERATION);
            gl.generate_mipmap(gl::PROXY_TEXTURE_2D);
            assert_eq!(error(gl), gl::INVALID_ENUM);
        })
        .unwrap();
}

#[test]
fn mipmaps_of_bordered_and_empty_images() {
    // Found by the random calls: a bordered 1D image has no border in y, and an empty
    // image has no smaller levels (both once panicked).
    context()
        .with(|gl| {
            gl.bind_texture(gl::TEXTURE_1D, 1);
            let texels: Vec<u8> = (0..6u8).flat_map(|i| [i * 40, 0, 0, 255]).collect();
            gl.tex_image_1d(
                gl::TEXTURE_1D,
                0,
                gl::RGBA as i32,
                6,
                1,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&texels),
            );
            gl.generate_mipmap(gl::TEXTURE_1D);
            assert_eq!(error(gl), gl::NO_ERROR);
            // The inner 4 texels (40, 80, 120, 160) average in pairs.
            assert_eq!(level_param(gl, gl::TEXTURE_1D, 1, gl::TEXTURE_WIDTH), 2);
            let mut level1 = [0u8; 8];
            gl.get_tex_image(gl::TEXTURE_1D, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut level1);
            assert_eq!([level1[0], level1[4]], [60, 140]);
            gl.bind_texture(gl::TEXTURE_2D, 2);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
            gl.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 0, 5, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
            gl.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, 3, 0, 0);
            gl.generate_mipmap(gl::TEXTURE_2D);
            assert_eq!(error(gl), gl::NO_ERROR);
            assert_eq!(level_param(gl, gl::TEXTURE_2D, 1, gl::TEXTURE_WIDTH), 0);
        })
        .unwrap();
}
