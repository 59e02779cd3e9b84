//! `NameTable<T>`: the map from GL object names to objects for one object kind.
//!
//! GL 2.1 §2.9 (and the same rule for every object kind): a name is an unsigned integer;
//! 0 never names an object. `glGen*` *reserves* names (an entry with no object yet);
//! the first bind of a name creates its object (`Some(Arc<T>)`); `glDelete*` frees
//! the name. Bind points hold the `Arc`, so an object deleted while still bound in another
//! context lives on there until that binding goes, and its name may meanwhile be reused.

use std::collections::HashMap;
use std::sync::Arc;

#[derive(Debug)]
pub struct NameTable<T> {
    /// `None`: reserved by `glGen*`, no object yet.
    entries: HashMap<u32, Option<Arc<T>>>,
    /// Where the search for the next unused name starts.
    next: u32,
}

impl<T> Default for NameTable<T> {
    fn default() -> Self {
        NameTable { entries: HashMap::new(), next: 1 }
    }
}

impl<T> NameTable<T> {
    /// Reserves `count` unused names. Names ascend from the last one handed out, as Mesa
    /// hands them out, wrapping past `u32::MAX` and skipping used ones. Returns `None`
    /// (reserving nothing) if fewer than `count` names are free.
    pub fn reserve(&mut self, count: usize) -> Option<Vec<u32>> {
        let free = (u32::MAX as usize) - self.entries.len();
        if count > free {
            return None;
        }
        let mut names = Vec::new();
        names.try_reserve_exact(count).ok()?;
        self.entries.try_reserve(count).ok()?;
        while names.len() < count {
            let candidate = self.next;
            self.next = if self.next == u32::MAX { 1 } else { self.next + 1 };
            if let std::collections::hash_map::Entry::Vacant(slot) = self.entries.entry(candidate) {
                slot.insert(None);
                names.push(candidate);
            }
        }
        Some(names)
    }

    /// The object named `name`, if one has been created.
    pub fn get(&self, name: u32) -> Option<&Arc<T>> {
        self.entries.get(&name).and_then(Option::as_ref)
    }

    /// Whether `name` is in use (reserved or holding an object).
    pub fn is_reserved(&self, name: u32) -> bool {
        self.entries.contains_key(&name)
    }

    /// The object named `name`, created with `make` on first use (the first bind).
    /// `name` must not be 0.
    pub fn get_or_create(&mut self, name: u32, make: impl FnOnce() -> T) -> Arc<T> {
        debug_assert_ne!(name, 0, "name 0 is never an object");
        self.entries.entry(name).or_insert(None).get_or_insert_with(|| Arc::new(make())).clone()
    }

    /// Reserves `count` (≥ 1) consecutive unused names and returns the first, or `None`
    /// if no such run exists (display lists, GL 2.1 §5.4: `glGenLists` returns a run
    /// of names). The run is the lowest one past the largest used name, else the
    /// first gap that fits, as Mesa finds it.
    pub fn reserve_run(&mut self, count: u32) -> Option<u32> {
        debug_assert!(count > 0);
        let mut used: Vec<u32> = self.entries.keys().copied().collect();
        used.sort_unstable();
        let after_last = used.last().map_or(Some(1), |&max| max.checked_add(1));
        let fits = |start: u32| start.checked_add(count - 1).is_some();
        let start = match after_last.filter(|&s| fits(s)) {
            Some(start) => start,
            None => {
                let mut start = 1u32;
                let mut found = None;
                for &name in &used {
                    if name - start >= count {
                        found = Some(start);
                        break;
                    }
                    start = name + 1;
                }
                found?
            }
        };
        self.entries.try_reserve(count as usize).ok()?;
        for name in start..=start + (count - 1) {
            self.entries.insert(name, None);
        }
        Some(start)
    }

    /// Makes `object` the object named `name` (0 excluded), replacing any other.
    pub fn insert(&mut self, name: u32, object: Arc<T>) {
        debug_assert_ne!(name, 0, "name 0 is never an object");
        self.entries.insert(name, Some(object));
    }

    /// Frees `name`; returns its object if it had one. Unused names are ignored.
    pub fn remove(&mut self, name: u32) -> Option<Arc<T>> {
        self.entries.remove(&name).flatten()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gen_reserves_bind_creates_delete_frees() {
        let mut t: NameTable<i32> = NameTable::default();
        let names = t.reserve(3).unwrap();
        assert_eq!(names, vec![1, 2, 3]);
        assert!(t.is_reserved(2) && t.get(2).is_none());
        let obj = t.get_or_create(2, || 7);
        assert_eq!(*obj, 7);
        assert!(Arc::ptr_eq(&obj, t.get(2).unwrap()));
        assert!(t.remove(2).is_some());
        assert!(!t.is_reserved(2));
        // Names already used are skipped, 0 never appears.
        t.get_or_create(5, || 1);
        t.next = 4;
        assert_eq!(t.reserve(2).unwrap(), vec![4, 6]);
    }

    #[test]
    fn runs_of_names_are_consecutive_and_unused() {
        let mut t: NameTable<()> = NameTable::default();
        assert_eq!(t.reserve_run(3), Some(1));
        assert_eq!(t.reserve_run(2), Some(4));
        t.insert(u32::MAX, Arc::new(()));
        // Nothing fits past the largest name: the first gap that fits.
        t.remove(2);
        t.remove(3);
        assert_eq!(t.reserve_run(3), Some(6));
        assert_eq!(t.reserve_run(2), Some(2));
        assert!(t.is_reserved(2) && t.is_reserved(3));
    }

    #[test]
    fn reserving_more_names_than_exist_fails_cleanly() {
        let mut t: NameTable<()> = NameTable::default();
        assert!(t.reserve(usize::MAX).is_none());
        assert_eq!(t.reserve(1).unwrap(), vec![1]);
    }
}
