//! The share group: the object namespaces that contexts created with a share context
//! have in common (GL 2.1 appendix D; lecture notes §4, "object model": instances
//! identified by unsigned integer names, commands working on targets an object is bound to). One `NameTable` per object kind, each behind its
//! own mutex.
//!
//! Lock order (never reversed): a context's state mutex, then a share-group table, then
//! an object's own mutex. A table lock is held only while names are looked up or
//! changed, never across a draw.

pub mod buffer;
pub mod list;
pub mod name_table;
pub mod texture;

pub use name_table::NameTable;

use std::sync::{Mutex, MutexGuard};

/// Objects shared between contexts of one share group.
#[derive(Debug, Default)]
pub struct ShareGroup {
    pub buffers: Mutex<NameTable<buffer::Buffer>>,
    pub textures: Mutex<NameTable<texture::Texture>>,
    /// Display lists (GL 2.1 §5.4): every name `glGenLists` or `glEndList` made holds a
    /// list (possibly empty); executions hold the `Arc` while they run.
    pub lists: Mutex<NameTable<list::DisplayList>>,
}

/// Locks a mutex, recovering the data if a panic poisoned it: every command validates
/// before it mutates, so the data behind a poisoned lock is still consistent.
pub fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    mutex.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}
