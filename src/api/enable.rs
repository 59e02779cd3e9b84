//! `glEnable`, `glDisable`, `glIsEnabled` (GL 2.1 §2.11.4 and the enables of every
//! chapter; table 6.x lists them).

use super::Gl;
use crate::error::{GlError, GlResult};
use crate::objects::list::Command;
use crate::state::{Cap, UnitCap};
use crate::types::{GLboolean, GLenum};

/// A decoded capability: global, or one of the active texture unit's.
enum AnyCap {
    Global(Cap),
    Unit(UnitCap),
}

fn decode(call: &'static str, cap: GLenum) -> GlResult<AnyCap> {
    if let Ok(c) = Cap::try_from(cap) {
        Ok(AnyCap::Global(c))
    } else if let Ok(c) = UnitCap::try_from(cap) {
        Ok(AnyCap::Unit(c))
    } else {
        Err(GlError::invalid_enum(call, "cap", cap))
    }
}

impl Gl {
    fn set_capability(&mut self, call: &'static str, cap: GLenum, on: bool) -> GlResult {
        match decode(call, cap)? {
            AnyCap::Global(c) => self.state.enables.set(c, on),
            AnyCap::Unit(c) => self.state.enables.set_unit(self.state.active_texture, c, on),
        }
        Ok(())
    }

    pub fn enable(&mut self, cap: GLenum) {
        if self.lists.recording {
            return self.compile(Command::Enable(cap));
        }
        if self.reject_in_begin_end("glEnable") {
            return Default::default();
        }
        let r = self.set_capability("glEnable", cap, true);
        if r.is_ok() && cap == crate::enums::COLOR_MATERIAL {
            // GL 2.1 §2.14.3: the tracked parameters take the current colour at once.
            self.track_current_color();
        }
        self.record(r)
    }

    pub fn disable(&mut self, cap: GLenum) {
        if self.lists.recording {
            return self.compile(Command::Disable(cap));
        }
        if self.reject_in_begin_end("glDisable") {
            return Default::default();
        }
        let r = self.set_capability("glDisable", cap, false);
        self.record(r)
    }

    pub fn is_enabled(&mut self, cap: GLenum) -> GLboolean {
        if self.reject_in_begin_end("glIsEnabled") {
            return Default::default();
        }
        if let Some(on) = self.client_capability(cap) {
            return on as GLboolean;
        }
        let r = decode("glIsEnabled", cap).map(|c| match c {
            AnyCap::Global(c) => self.state.enables.get(c),
            AnyCap::Unit(c) => self.state.enables.get_unit(self.state.active_texture, c),
        });
        self.record(r) as GLboolean
    }

    /// Whether a capability is enabled, for queries that already decoded it.
    pub(crate) fn capability(&self, cap: GLenum) -> Option<bool> {
        match decode("glGet", cap).ok()? {
            AnyCap::Global(c) => Some(self.state.enables.get(c)),
            AnyCap::Unit(c) => Some(self.state.enables.get_unit(self.state.active_texture, c)),
        }
    }
}
