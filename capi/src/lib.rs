//! libminigl: the C library. The `gl*` entry points, the OSMesa-compatible context API
//! (`OSMesa*`) and minigl's own small context API (`mgl*`), declared in
//! `include/minigl.h`.
//!
//! Every exported function is written as one row of an [`exports!`] invocation. A row is
//! either a forward (`fn glClear(mask: GLbitfield) => gl::Clear;`) or a function with a
//! body. From each row the macro generates
//!
//! - the `#[unsafe(no_mangle)] pub unsafe extern "C" fn`, whose body runs inside
//!   [`boundary`]: a `catch_unwind` that turns a panic into the row's zero value and a
//!   recorded `GL_OUT_OF_MEMORY` (GL's "state is undefined" error), so no panic crosses
//!   the C ABI (DESIGN.md, principle 8);
//! - an entry `ProcEntry { name, address }` in the module's table (the invocation names
//!   it), which `OSMesaGetProcAddress` searches: every export is findable by name.
//!
//! Pointers from C are checked by the layer below (`minigl::gl` turns a null pointer
//! where GL needs memory into `GL_INVALID_VALUE`), and context handles are looked up in
//! a table of live handles ([`handles`]), never dereferenced.

#![allow(non_snake_case)]

mod gl_entry_points;
mod handles;
pub mod mgl;
pub mod osmesa;

use std::panic::{AssertUnwindSafe, catch_unwind};

/// What an export returns when its body panicked (and what GL returns after an error):
/// zero, false, a null pointer, `None`.
pub trait ZeroValue {
    fn zero() -> Self;
}

macro_rules! zero_is_default {
    ($($t:ty),*) => { $(impl ZeroValue for $t { fn zero() -> Self { <$t>::default() } })* };
}
zero_is_default!((), u8, i8, u16, i16, u32, i32, u64, i64, usize, isize, f32, f64);

impl<T> ZeroValue for *const T {
    fn zero() -> Self {
        std::ptr::null()
    }
}

impl<T> ZeroValue for *mut T {
    fn zero() -> Self {
        std::ptr::null_mut()
    }
}

impl<T> ZeroValue for Option<T> {
    fn zero() -> Self {
        None
    }
}

/// Runs the body of the export `name`; a panic becomes `R::zero()`, a message on standard
/// error and `GL_OUT_OF_MEMORY` on the calling thread's current context. Every export
/// goes through here (the `exports!` macro writes the call).
#[inline]
pub fn boundary<R: ZeroValue>(name: &'static str, body: impl FnOnce() -> R) -> R {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(value) => value,
        Err(payload) => report_panic(name, payload),
    }
}

/// The panicking side of [`boundary`], kept out of line so the calls that do not panic
/// stay small.
#[cold]
#[inline(never)]
fn report_panic<R: ZeroValue>(name: &'static str, payload: Box<dyn std::any::Any + Send>) -> R {
    let message = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".to_string());
    eprintln!("minigl: internal error in {name}: {message}");
    // Recording may itself fail (no current context, or the context is busy):
    // the zero value is then the only report, besides the message above.
    let _ = catch_unwind(|| {
        if let Some(context) = minigl::Context::current() {
            let error = minigl::GlError::out_of_memory(name, format!("internal error: {message}"));
            let _ = context.record_error(error);
        }
    });
    R::zero()
}

/// One row of a name → function table that `OSMesaGetProcAddress` searches.
#[derive(Debug, Clone, Copy)]
pub struct ProcEntry {
    pub name: &'static str,
    pub address: unsafe extern "C" fn(),
}

/// Every export of the library, in the order the tables list them.
pub fn exported_procs() -> impl Iterator<Item = &'static ProcEntry> {
    gl_entry_points::GL_PROCS.iter().chain(osmesa::OSMESA_PROCS).chain(mgl::MGL_PROCS)
}

/// The export named `name`, if the library has it.
pub fn find_proc(name: &[u8]) -> Option<unsafe extern "C" fn()> {
    exported_procs().find(|p| p.name.as_bytes() == name).map(|p| p.address)
}

/// Generates exported C functions and their name → pointer table.
///
/// ```text
/// exports! {
///     table GL_PROCS;
///     /// Doc comment.
///     fn glClear(mask: GLbitfield) => gl::Clear;               // forward to a Rust fn
///     fn mglReleaseCurrent() { minigl::Context::release_current() }  // or a body
/// }
/// ```
///
/// A forward calls the function with the same arguments (inside `unsafe`, for the
/// `unsafe fn`s of `minigl::gl` that take pointers). A body is the function's Rust code.
/// Either way it runs inside [`boundary`].
macro_rules! exports {
    (
        table $table:ident;
        $(
            $(#[$meta:meta])*
            fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?
                $(=> $forward:path;)? $($body:block)?
        )*
    ) => {
        $(
            $(#[$meta])*
            ///
            /// # Safety
            /// Pointer arguments must be null or valid for what the function reads or
            /// writes (as the C API documents); null where memory is needed is an error,
            /// never a dereference.
            #[unsafe(no_mangle)]
            #[allow(unused_unsafe, clippy::too_many_arguments)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                $crate::boundary(stringify!($name), move || {
                    $crate::exports!(@body [$($forward)?] [$($body)?] ($($arg),*))
                })
            }
        )*

        /// The exports of this module, by name.
        #[allow(clippy::useless_transmute)] // for rows of type `fn()` already
        pub(crate) static $table: &[$crate::ProcEntry] = &[
            $(
                $crate::ProcEntry {
                    name: stringify!($name),
                    // SAFETY: only the type changes; `OSMesaGetProcAddress` callers cast
                    // the pointer back to the function's real type before calling it.
                    address: unsafe {
                        std::mem::transmute::<unsafe extern "C" fn($($ty),*) $(-> $ret)?, unsafe extern "C" fn()>(
                            $name,
                        )
                    },
                },
            )*
        ];
    };
    (@body [$forward:path] [] ($($arg:ident),*)) => {
        unsafe { $forward($($arg),*) }
    };
    (@body [] [$body:block] ($($arg:ident),*)) => {
        $body
    };
}
pub(crate) use exports;

#[cfg(test)]
mod tests {
    use super::*;
    use minigl::gl;

    #[test]
    fn boundary_passes_values_through() {
        assert_eq!(boundary("t", || 7u32), 7);
        assert_eq!(boundary("t", || Some(3u8)), Some(3));
    }

    #[test]
    fn a_panic_becomes_the_zero_value_and_gl_out_of_memory() {
        let context = minigl::Context::builder(2, 2).build().unwrap();
        context.make_current().unwrap();
        assert_eq!(boundary("glTest", || -> u32 { panic!("test panic") }), 0);
        assert!(boundary("glTest", || -> *const u8 { panic!("test panic") }).is_null());
        assert!(boundary("glTest", || -> OptionFn { panic!("test panic") }).is_none());
        // The first error is kept; the context still works afterwards.
        assert_eq!(gl::GetError(), gl::OUT_OF_MEMORY);
        assert_eq!(gl::GetError(), gl::NO_ERROR);
        // A panic while the context's state is locked (poisoning its mutex) leaves the
        // context usable too.
        boundary("glTest", || context.with(|_| -> () { panic!("inside with") }).unwrap());
        assert_eq!(gl::GetError(), gl::OUT_OF_MEMORY);
        gl::Enable(gl::SCISSOR_TEST);
        assert_eq!(gl::IsEnabled(gl::SCISSOR_TEST), gl::TRUE);
        minigl::Context::release_current();
        // Without a current context a panic is only the zero value.
        assert_eq!(boundary("glTest", || -> i32 { panic!("no context") }), 0);
    }

    type OptionFn = Option<unsafe extern "C" fn()>;

    #[test]
    fn every_export_is_in_one_table_once() {
        let mut names: Vec<&str> = exported_procs().map(|p| p.name).collect();
        let count = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), count, "a name is in the tables twice");
        for name in names {
            assert!(
                name.starts_with("gl") || name.starts_with("OSMesa") || name.starts_with("mgl"),
                "{name}"
            );
            assert!(find_proc(name.as_bytes()).is_some(), "{name} not found");
        }
        assert!(find_proc(b"glClearColor").is_some());
        assert!(find_proc(b"glClearColorx").is_none());
        assert!(find_proc(b"").is_none());
    }
}
