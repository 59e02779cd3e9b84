//! The current vertex attributes (GL 2.1 §2.7, table 6.5; the `GL_CURRENT_BIT` group):
//! what `glColor`, `glNormal`, `glTexCoord`, … set and every later vertex inherits.

use super::arrays::MAX_VERTEX_ATTRIBS;
use super::enable::MAX_TEXTURE_UNITS;

#[derive(Debug, Clone, PartialEq)]
pub struct CurrentState {
    pub color: [f32; 4],
    pub secondary_color: [f32; 4],
    pub index: f32,
    pub texcoords: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub normal: [f32; 3],
    pub fog_coord: f32,
    pub edge_flag: bool,
    /// The current generic attributes of `glVertexAttrib` (GL 2.1 §2.7), (0, 0, 0, 1)
    /// initially. Entry 0 is never read: attribute 0 is the vertex position.
    pub generic: [[f32; 4]; MAX_VERTEX_ATTRIBS],
    /// The current raster position (§2.13), in this group as table 6.5 has it.
    pub raster: super::raster_pos::RasterPos,
}

impl Default for CurrentState {
    fn default() -> Self {
        CurrentState {
            color: [1.0; 4],
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            index: 1.0,
            texcoords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            normal: [0.0, 0.0, 1.0],
            fog_coord: 0.0,
            edge_flag: true,
            generic: [[0.0, 0.0, 0.0, 1.0]; MAX_VERTEX_ATTRIBS],
            raster: Default::default(),
        }
    }
}
