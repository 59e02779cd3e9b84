//! The vertex stage: object-space vertices with their attributes in, clip-space vertices
//! with their varyings out (GL 2.1 §2.11–2.14).
//!
//! A vertex leaving this stage carries its clip-space position and a flat array of
//! *varyings*, laid out by the `slot` constants: primary colour, secondary colour, fog
//! coordinate; then eight floats a draw uses for one of two things, the back colours of
//! two-sided Gouraud lighting or the eye-space position and normal Phong shading
//! interpolates (a draw never needs both: Phong shading lights the back face per
//! fragment); then four texture coordinates per unit. Later stages (clipping,
//! rasterization) interpolate the first `varying_count` floats of that array without
//! knowing what they mean, so one interpolation loop serves every attribute; the order
//! puts what most draws need first.
//!
//! The stage runs over a whole batch at once, structure of arrays in and out.
//! [`VertexBatch`] holds the vertices of a draw one array per attribute, and an
//! attribute that no vertex of the batch changed (the normal of a flat surface, the
//! colour of an unlit mesh, seven of the eight texture units) is one value, not an array:
//! `glVertex` appends only the position and the attributes that vary, and the stage works
//! out a uniform attribute's contribution (an eye normal, a transformed texture
//! coordinate) once. [`ShadedBatch`] holds the result: the clip positions, and per
//! vertex only the leading varyings the draw's program writes (nine floats for Gouraud
//! lighting, not the fifty of [`Varyings`]), packed; the later stages widen a vertex to
//! a [`ClipVertex`] only when it has to be clipped.
//!
//! The fixed-function transform is a built-in program implementing [`VertexShader`], the
//! trait user vertex programs will implement too (DESIGN.md, principle 5).

use super::lighting::Lighting;
use super::texgen::TexGen;
use crate::state::current::CurrentState;
use crate::state::enable::MAX_TEXTURE_UNITS;
use glam::{Mat3, Mat4, Vec3, Vec4};
use std::collections::TryReserveError;

/// Where each attribute sits in [`Varyings`].
pub mod slot {
    pub const COLOR: usize = 0;
    pub const SECONDARY_COLOR: usize = 4;
    pub const FOG: usize = 8;
    /// Two-sided lighting (GL 2.1 §2.14.1): the back face's primary and secondary
    /// colours, written only when the draw lights both faces per vertex; a back-facing
    /// polygon copies them over the front colours ([`super::use_back_colors`], §2.14.7).
    pub const BACK_COLOR: usize = 9;
    pub const BACK_SECONDARY_COLOR: usize = BACK_COLOR + 4;
    /// Phong shading (`MGL_PHONG`): the eye-space position (x/w, y/w, z/w) and normal,
    /// in the floats two-sided Gouraud lighting uses for the back colours.
    pub const EYE_POSITION: usize = BACK_COLOR;
    pub const EYE_NORMAL: usize = EYE_POSITION + 3;
    pub const TEXCOORD0: usize = BACK_SECONDARY_COLOR + 4;
    /// The derived point size (GL 2.1 §3.3), written when point sizes are attenuated by
    /// distance. Past the interpolated varyings: read by the point rasterizer only.
    pub const POINT_SIZE: usize = TEXCOORD0 + 4 * super::MAX_TEXTURE_UNITS;
}

pub const MAX_VARYINGS: usize = slot::POINT_SIZE + 1;

/// Two-sided lighting's colour selection for a back-facing polygon (GL 2.1 §2.14.7): the
/// back colours replace the front ones.
pub fn use_back_colors(varyings: &mut Varyings) {
    varyings.copy_within(slot::BACK_COLOR..slot::BACK_COLOR + 8, slot::COLOR);
}

/// The varyings of one vertex or fragment.
pub type Varyings = [f32; MAX_VARYINGS];

/// Exact equality for the batch's "same value as before" test: bit patterns, so that a
/// uniform attribute is the very value every vertex would have carried (−0 is not 0).
pub trait SameBits: Copy {
    fn same_bits(&self, other: &Self) -> bool;
}

impl SameBits for f32 {
    fn same_bits(&self, other: &Self) -> bool {
        self.to_bits() == other.to_bits()
    }
}

impl<const N: usize> SameBits for [f32; N] {
    fn same_bits(&self, other: &Self) -> bool {
        self.iter().zip(other).all(|(a, b)| a.to_bits() == b.to_bits())
    }
}

impl SameBits for bool {
    fn same_bits(&self, other: &Self) -> bool {
        self == other
    }
}

impl SameBits for u32 {
    fn same_bits(&self, other: &Self) -> bool {
        self == other
    }
}

/// One attribute of a [`VertexBatch`]: one value for every vertex until a vertex differs
/// from it, then one value per vertex.
#[derive(Debug, Clone, Default)]
pub struct Attribute<T> {
    first: T,
    per_vertex: Vec<T>,
    varies: bool,
}

impl<T: SameBits> Attribute<T> {
    /// Starts a batch whose vertices have `value` until told otherwise.
    fn start(&mut self, value: T) {
        self.first = value;
        self.per_vertex.clear();
        self.varies = false;
    }

    /// Whether a vertex with `value` needs no change: the attribute varies already, or
    /// `value` is its uniform value.
    #[inline]
    fn keeps(&self, value: &T) -> bool {
        self.varies || value.same_bits(&self.first)
    }

    /// The vertices from the `count`-th on have `value`, which differs from the uniform
    /// value: with no vertex yet it becomes the uniform value, else the attribute
    /// becomes per-vertex, the `count` vertices so far keeping the uniform value. Fails,
    /// changing nothing, when memory runs out.
    fn become_(&mut self, value: T, count: usize) -> Result<(), TryReserveError> {
        if count == 0 {
            self.first = value;
        } else {
            self.per_vertex.try_reserve(count + 1)?;
            self.per_vertex.resize(count, self.first);
            self.varies = true;
        }
        Ok(())
    }

    /// Gives every vertex its own value, from `values` (vertex arrays fill a batch in
    /// bulk, GL 2.1 §2.8). Fails, changing nothing, when memory runs out.
    pub fn set_per_vertex(
        &mut self,
        values: impl ExactSizeIterator<Item = T>,
    ) -> Result<(), TryReserveError> {
        let mut per_vertex = std::mem::take(&mut self.per_vertex);
        per_vertex.clear();
        let reserved = per_vertex.try_reserve(values.len());
        if reserved.is_ok() {
            per_vertex.extend(values);
            self.varies = true;
        }
        self.per_vertex = per_vertex;
        reserved
    }

    /// The value of vertex `i`.
    #[inline]
    pub fn get(&self, i: usize) -> T {
        if self.varies { self.per_vertex[i] } else { self.first }
    }

    /// The value of every vertex, if they share one.
    #[inline]
    pub fn uniform(&self) -> Option<T> {
        (!self.varies).then_some(self.first)
    }

    pub fn varies(&self) -> bool {
        self.varies
    }
}

/// The vertices of one draw, one array per attribute (see the top of this file).
#[derive(Debug, Clone, Default)]
pub struct VertexBatch {
    pub positions: Vec<Vec4>,
    pub color: Attribute<[f32; 4]>,
    pub secondary_color: Attribute<[f32; 4]>,
    pub normal: Attribute<[f32; 3]>,
    pub texcoords: [Attribute<[f32; 4]>; MAX_TEXTURE_UNITS],
    pub fog_coord: Attribute<f32>,
    pub edge_flag: Attribute<bool>,
    /// The index of the material each vertex is lit with ([`ObjectVertex::material`]).
    pub material: Attribute<u32>,
    /// The material index of the next vertex.
    next_material: u32,
    /// One bit per attribute that varies (the `AttributeValue::bit`s): a vertex appends
    /// to these arrays only, and to none but the positions' while it is 0.
    varying: u16,
}

/// The two passes of [`VertexBatch::push_varying`].
#[derive(Clone, Copy)]
enum Pass {
    Reserve,
    Push,
}

impl Pass {
    fn run<T: SameBits>(self, a: &mut Attribute<T>, value: T) -> Result<(), TryReserveError> {
        match self {
            Pass::Reserve => a.per_vertex.try_reserve(1),
            Pass::Push => {
                a.per_vertex.push(value);
                Ok(())
            }
        }
    }
}

/// Which attribute a [`VertexBatch::may_change`] call is about, with its coming value.
#[derive(Debug, Clone, Copy)]
pub enum AttributeValue {
    Color([f32; 4]),
    SecondaryColor([f32; 4]),
    Normal([f32; 3]),
    TexCoord(usize, [f32; 4]),
    FogCoord(f32),
    EdgeFlag(bool),
    Material(u32),
}

/// [`AttributeValue::Color`]'s and [`AttributeValue::Normal`]'s bits.
const COLOR_BIT: u16 = 1;
const NORMAL_BIT: u16 = 1 << 2;

impl AttributeValue {
    /// The attribute's bit in [`VertexBatch::varying`]: texture unit u is bit 6 + u.
    fn bit(&self) -> u16 {
        match *self {
            AttributeValue::Color(_) => COLOR_BIT,
            AttributeValue::SecondaryColor(_) => 1 << 1,
            AttributeValue::Normal(_) => NORMAL_BIT,
            AttributeValue::FogCoord(_) => 1 << 3,
            AttributeValue::EdgeFlag(_) => 1 << 4,
            AttributeValue::Material(_) => 1 << 5,
            AttributeValue::TexCoord(unit, _) => 1 << (6 + unit),
        }
    }
}

impl VertexBatch {
    /// Empties the batch (keeping its memory) for vertices whose attributes are
    /// `current`'s, with material 0, until [`may_change`](Self::may_change) says
    /// otherwise.
    pub fn start(&mut self, current: &CurrentState) {
        self.positions.clear();
        self.color.start(current.color);
        self.secondary_color.start(current.secondary_color);
        self.normal.start(current.normal);
        for (t, &value) in self.texcoords.iter_mut().zip(&current.texcoords) {
            t.start(value);
        }
        self.fog_coord.start(current.fog_coord);
        self.edge_flag.start(current.edge_flag);
        self.material.start(0);
        self.next_material = 0;
        self.varying = 0;
    }

    pub fn len(&self) -> usize {
        self.positions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// The vertices from the next one on may carry `value`: call before the current
    /// attribute changes. Fails, changing nothing, when memory runs out. Inline and
    /// cheap while nothing changes: the attribute varies already, or keeps its value.
    #[inline]
    pub fn may_change(&mut self, value: AttributeValue) -> Result<(), TryReserveError> {
        use AttributeValue::*;
        if let Material(m) = value {
            self.next_material = m;
        }
        let kept = match &value {
            Color(c) => self.color.keeps(c),
            SecondaryColor(c) => self.secondary_color.keeps(c),
            Normal(n) => self.normal.keeps(n),
            TexCoord(unit, t) => self.texcoords[*unit].keeps(t),
            FogCoord(f) => self.fog_coord.keeps(f),
            EdgeFlag(e) => self.edge_flag.keeps(e),
            Material(m) => self.material.keeps(m),
        };
        if kept { Ok(()) } else { self.change(value) }
    }

    #[cold]
    #[inline(never)]
    fn change(&mut self, value: AttributeValue) -> Result<(), TryReserveError> {
        use AttributeValue::*;
        let n = self.positions.len();
        match value {
            Color(c) => self.color.become_(c, n)?,
            SecondaryColor(c) => self.secondary_color.become_(c, n)?,
            Normal(v) => self.normal.become_(v, n)?,
            TexCoord(unit, t) => self.texcoords[unit].become_(t, n)?,
            FogCoord(f) => self.fog_coord.become_(f, n)?,
            EdgeFlag(e) => self.edge_flag.become_(e, n)?,
            Material(m) => self.material.become_(m, n)?,
        }
        if n > 0 {
            self.varying |= value.bit();
        }
        Ok(())
    }

    /// Appends a vertex at `position` with the attributes `current` (and the material
    /// of the last `may_change`): the varying attributes take their value from it, the
    /// uniform ones already have it (the caller announced every change with
    /// `may_change`). Fails, changing nothing, when memory runs out.
    #[inline]
    pub fn push(&mut self, position: Vec4, current: &CurrentState) -> Result<(), TryReserveError> {
        self.positions.try_reserve(1)?;
        match self.varying {
            0 => {}
            // The common cases of lit and of coloured meshes: only the normal, or
            // only the colour, varies.
            NORMAL_BIT => {
                self.normal.per_vertex.try_reserve(1)?;
                self.normal.per_vertex.push(current.normal);
            }
            COLOR_BIT => {
                self.color.per_vertex.try_reserve(1)?;
                self.color.per_vertex.push(current.color);
            }
            _ => self.push_varying(current)?,
        }
        self.positions.push(position);
        Ok(())
    }

    /// Appends the varying attributes' values: room for all of them first, so that a
    /// failure appends none.
    fn push_varying(&mut self, c: &CurrentState) -> Result<(), TryReserveError> {
        for pass in [Pass::Reserve, Pass::Push] {
            let mut bits = self.varying;
            while bits != 0 {
                let bit = bits.trailing_zeros();
                bits &= bits - 1;
                match bit {
                    0 => pass.run(&mut self.color, c.color)?,
                    1 => pass.run(&mut self.secondary_color, c.secondary_color)?,
                    2 => pass.run(&mut self.normal, c.normal)?,
                    3 => pass.run(&mut self.fog_coord, c.fog_coord)?,
                    4 => pass.run(&mut self.edge_flag, c.edge_flag)?,
                    5 => pass.run(&mut self.material, self.next_material)?,
                    unit => {
                        let unit = unit as usize - 6;
                        pass.run(&mut self.texcoords[unit], c.texcoords[unit])?
                    }
                }
            }
        }
        Ok(())
    }

    /// Gives the first `count` vertices `value` for its attribute (display lists: the
    /// vertices of a stored batch that take the current value at execution). `count`
    /// covers every vertex when the attribute is uniform.
    pub fn inherit(&mut self, value: AttributeValue, count: usize) {
        fn set<T: SameBits>(a: &mut Attribute<T>, v: T, count: usize, len: usize) {
            if !a.varies && count < len {
                // The later vertices keep the uniform value: per vertex from here on.
                a.per_vertex.clear();
                a.per_vertex.resize(len, a.first);
                a.varies = true;
            }
            if a.varies {
                let n = count.min(a.per_vertex.len());
                a.per_vertex[..n].fill(v);
            } else {
                a.first = v;
            }
        }
        use AttributeValue::*;
        let len = self.len();
        match value {
            Color(c) => set(&mut self.color, c, count, len),
            SecondaryColor(c) => set(&mut self.secondary_color, c, count, len),
            Normal(n) => set(&mut self.normal, n, count, len),
            TexCoord(u, t) => set(&mut self.texcoords[u], t, count, len),
            FogCoord(f) => set(&mut self.fog_coord, f, count, len),
            EdgeFlag(e) => set(&mut self.edge_flag, e, count, len),
            Material(m) => set(&mut self.material, m, count, len),
        }
    }

    /// Vertex `i` with all its attributes (for per-vertex programs and tests).
    pub fn vertex(&self, i: usize) -> ObjectVertex {
        ObjectVertex {
            position: self.positions[i],
            color: self.color.get(i),
            secondary_color: self.secondary_color.get(i),
            normal: self.normal.get(i),
            texcoords: std::array::from_fn(|u| self.texcoords[u].get(i)),
            fog_coord: self.fog_coord.get(i),
            edge_flag: self.edge_flag.get(i),
            material: self.material.get(i),
        }
    }

    /// A batch of `vertices` (every attribute per vertex where they differ), built as
    /// immediate mode builds one.
    pub fn from_vertices(vertices: &[ObjectVertex]) -> Self {
        let mut batch = VertexBatch::default();
        let current = |v: &ObjectVertex| CurrentState {
            color: v.color,
            secondary_color: v.secondary_color,
            texcoords: v.texcoords,
            normal: v.normal,
            fog_coord: v.fog_coord,
            edge_flag: v.edge_flag,
            ..CurrentState::default()
        };
        batch.start(&vertices.first().map(current).unwrap_or_default());
        for v in vertices {
            use AttributeValue::*;
            let changes = [Color(v.color), SecondaryColor(v.secondary_color), Normal(v.normal)];
            let more = [FogCoord(v.fog_coord), EdgeFlag(v.edge_flag), Material(v.material)];
            let units = v.texcoords.iter().enumerate().map(|(unit, &t)| TexCoord(unit, t));
            for change in changes.into_iter().chain(more).chain(units) {
                batch.may_change(change).expect("test batches fit in memory");
            }
            batch.push(v.position, &current(v)).expect("test batches fit in memory");
        }
        batch
    }
}

/// The vertex stage's output for a batch: clip positions, and each vertex's first
/// `stride` varyings packed one vertex after the other (the rest are 0).
#[derive(Debug, Clone, Default)]
pub struct ShadedBatch {
    pub positions: Vec<Vec4>,
    pub varyings: Vec<f32>,
    pub stride: usize,
}

impl ShadedBatch {
    /// Empties the batch for `count` vertices of `stride` varyings, all 0.
    pub fn reset(&mut self, count: usize, stride: usize) {
        self.positions.clear();
        self.varyings.clear();
        self.varyings.resize(count * stride, 0.0);
        self.stride = stride;
    }

    pub fn len(&self) -> usize {
        self.positions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// The leading varyings of vertex `i`.
    #[inline]
    pub fn varyings(&self, i: usize) -> &[f32] {
        &self.varyings[i * self.stride..][..self.stride]
    }

    #[inline]
    pub fn varyings_mut(&mut self, i: usize) -> &mut [f32] {
        &mut self.varyings[i * self.stride..][..self.stride]
    }

    /// Vertex `i`'s varyings, widened to the full array.
    #[inline]
    pub fn full_varyings(&self, i: usize) -> Varyings {
        let mut varyings = [0.0; MAX_VARYINGS];
        varyings[..self.stride].copy_from_slice(self.varyings(i));
        varyings
    }

    /// Vertex `i` as a [`ClipVertex`] with `edge_flag`.
    #[inline]
    pub fn clip_vertex(&self, i: usize, edge_flag: bool) -> ClipVertex {
        ClipVertex { position: self.positions[i], varyings: self.full_varyings(i), edge_flag }
    }
}

/// A vertex as the application specified it (immediate mode, or fetched from arrays).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectVertex {
    pub position: Vec4,
    pub color: [f32; 4],
    pub secondary_color: [f32; 4],
    pub normal: [f32; 3],
    pub texcoords: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub fog_coord: f32,
    pub edge_flag: bool,
    /// The batch's material this vertex is lit with (`glMaterial` between `glBegin` and
    /// `glEnd`, §2.14.2): an index into the draw's [`Lighting`] surfaces; 0 outside.
    pub material: u32,
}

/// A vertex in clip coordinates, with its varyings (GL 2.1 §2.11).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClipVertex {
    pub position: Vec4,
    pub varyings: Varyings,
    /// Whether the polygon edge starting at this vertex is a boundary edge (§2.6.2).
    pub edge_flag: bool,
}

/// A vertex program: what the vertex stage runs for each vertex.
pub trait VertexShader {
    /// How many leading varyings the program writes (the others stay 0).
    fn varyings_written(&self) -> usize;

    fn shade(&self, input: &ObjectVertex) -> ClipVertex;

    /// Runs the program over a whole batch into `output` (reused across draws): by
    /// default vertex by vertex. A program that overrides it must give the same result.
    fn shade_batch(&self, input: &VertexBatch, output: &mut ShadedBatch) {
        let stride = self.varyings_written();
        output.reset(input.len(), stride);
        for i in 0..input.len() {
            let v = self.shade(&input.vertex(i));
            output.positions.push(v.position);
            output.varyings_mut(i).copy_from_slice(&v.varyings[..stride]);
        }
    }
}

/// How eye-space normals are brought back to unit length (GL 2.1 §2.11.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NormalScaling {
    /// Neither `GL_NORMALIZE` nor `GL_RESCALE_NORMAL`: the transformed normal as it is.
    None,
    /// `GL_RESCALE_NORMAL`: multiplied by the modelview's rescale factor.
    Rescale(f32),
    /// `GL_NORMALIZE`: divided by its length (wins over rescaling).
    Normalize,
}

/// The fixed-function transform (GL 2.1 §2.11): position by projection × modelview,
/// texture coordinates generated (§2.12.4) and transformed by each unit's texture
/// matrix, colours lit (§2.14) or passed through.
#[derive(Debug, Clone)]
pub struct FixedFunctionVertex {
    pub modelview_projection: Mat4,
    pub texture_matrices: [Mat4; MAX_TEXTURE_UNITS],
    /// Each unit's texture coordinate generation, `None` where no coordinate is
    /// generated (§2.12.4).
    pub texgen: [Option<TexGen>; MAX_TEXTURE_UNITS],
    /// How many texture units' coordinates the later stages use.
    pub texture_units_used: usize,
    /// The inverse transpose of the modelview's upper-left 3×3 (§2.11.3).
    pub normal_matrix: Mat3,
    pub normal_scaling: NormalScaling,
    /// Point size attenuation (GL 1.4, GL 2.1 §3.3), when `GL_POINT_DISTANCE_ATTENUATION`
    /// is not (1, 0, 0).
    pub point_attenuation: Option<PointAttenuation>,
    /// Fog with `GL_FOG_COORD_SRC` = `GL_FRAGMENT_DEPTH` (GL 2.1 §3.10): the modelview's
    /// third row, so that the fog varying is |z_eye| = |row · p|, the eye distance as
    /// §3.10 allows it to be approximated (and Mesa does). `None`: the fog varying is the
    /// vertex's fog coordinate (`GL_FOG_COORD`, or fog disabled).
    pub fog_depth_row: Option<Vec4>,
    /// The modelview: eye positions for lighting.
    pub modelview: Mat4,
    /// `GL_LIGHTING` (GL 2.1 §2.14.1): the colours come from the lighting equation.
    pub lighting: Option<Lighting>,
    /// Phong shading: the eye position and normal go to their slots for the fragment
    /// stage to light (`lighting` is then `None`, the colours are the vertex's own).
    pub eye_varyings: bool,
}

/// The derived size of a point (GL 2.1 §3.3):
/// `clamp(size · 1/√(a + b·d + c·d²), min, max)`, with d the distance from the eye
/// (the origin of eye space) to the vertex. (Mesa takes d = |z_eye| instead: the same on
/// the view axis, smaller off it.) Where a + b·d + c·d² ≤ 0 the size is `max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointAttenuation {
    pub modelview: Mat4,
    pub size: f32,
    /// (a, b, c).
    pub coefficients: [f32; 3],
    pub min: f32,
    pub max: f32,
}

impl PointAttenuation {
    pub fn derived_size(&self, object_position: Vec4) -> f32 {
        let eye = self.modelview * object_position;
        let d = if eye.w != 0.0 { eye.truncate().length() / eye.w.abs() } else { f32::INFINITY };
        let [a, b, c] = self.coefficients;
        let q = a + b * d + c * d * d;
        let factor = if q > 0.0 { 1.0 / q.sqrt() } else { f32::INFINITY };
        // max(min) then min(max): `max` wins when the two cross, as in Mesa.
        (self.size * factor).max(self.min).min(self.max)
    }
}

impl FixedFunctionVertex {
    /// A normal in eye coordinates: n_eye = (M⁻¹)ᵀ n, then rescaled or normalized as
    /// enabled (GL 2.1 §2.11.3). What lighting and texture generation consume.
    pub fn eye_normal(&self, normal: [f32; 3]) -> Vec3 {
        let n = self.normal_matrix * Vec3::from_array(normal);
        match self.normal_scaling {
            NormalScaling::None => n,
            NormalScaling::Rescale(factor) => n * factor,
            NormalScaling::Normalize => n.normalize_or_zero(),
        }
    }
}

impl FixedFunctionVertex {
    /// The eye normal texture generation reads: [`eye_normal`](Self::eye_normal), but
    /// under `GL_NORMALIZE` a zero normal is NaN, as Mesa's reciprocal square root makes
    /// it (lighting keeps 0).
    fn texgen_normal(&self, normal: [f32; 3]) -> Vec3 {
        match self.normal_scaling {
            NormalScaling::Normalize => {
                let n = self.normal_matrix * Vec3::from_array(normal);
                // `normalize_or_zero`'s product for any other length, bit for bit.
                n * n.length_recip()
            }
            _ => self.eye_normal(normal),
        }
    }

    /// The texture matrix generated coordinates go through: none for the identity,
    /// whose zero products would spread a NaN coordinate (a degenerate sphere map) into
    /// the others; Mesa skips it too.
    fn texgen_matrix(&self, unit: usize) -> Option<&Mat4> {
        Some(&self.texture_matrices[unit]).filter(|m| **m != Mat4::IDENTITY)
    }

    /// The texture coordinates of the vertex at `position` whose attribute is
    /// `texcoord`: generated where `generation` says, then through `matrix` (§2.12.4,
    /// §2.11.2). `normal` gives the texgen normal when a coordinate reads it. Both shading
    /// paths call this, so their results agree bit for bit.
    #[inline]
    fn generated_texcoord(
        &self,
        generation: &TexGen,
        matrix: Option<&Mat4>,
        texcoord: [f32; 4],
        position: Vec4,
        normal: impl FnOnce() -> Vec3,
    ) -> Vec4 {
        // W and 0 stand for what no coordinate reads.
        let eye = if generation.reads_eye() { self.modelview * position } else { Vec4::W };
        let normal = if generation.reads_normal() { normal() } else { Vec3::ZERO };
        let coords = generation.apply(texcoord, position, eye, normal);
        matrix.map_or(coords, |m| *m * coords)
    }

    /// The lit colours of `v` (GL 2.1 §2.14.1): the front face's into the colour slots,
    /// with two-sided lighting the back face's (back material, reversed normal) into the
    /// back slots.
    fn light(&self, lighting: &Lighting, v: &ObjectVertex, varyings: &mut Varyings) {
        let eye = self.modelview * v.position;
        let normal = self.eye_normal(v.normal);
        let surface = lighting.surface(v.material);
        let front = lighting.shade(eye, normal, &surface.front, v.color);
        varyings[slot::COLOR..slot::COLOR + 4].copy_from_slice(&front.primary);
        varyings[slot::SECONDARY_COLOR..slot::SECONDARY_COLOR + 4].copy_from_slice(&front.secondary);
        if lighting.two_sided {
            let back = lighting.shade(eye, -normal, &surface.back, v.color);
            varyings[slot::BACK_COLOR..slot::BACK_COLOR + 4].copy_from_slice(&back.primary);
            varyings[slot::BACK_SECONDARY_COLOR..][..4].copy_from_slice(&back.secondary);
        }
    }
}

impl FixedFunctionVertex {
    /// [`light`](Self::light) over a batch: the eye normal and the surface worked out
    /// once when every vertex shares them, the eye position only when the lighting reads
    /// it. Each vertex's colours are those `light` gives it, bit for bit.
    fn light_batch(&self, lighting: &Lighting, input: &VertexBatch, out: &mut ShadedBatch) {
        let uniform_normal = input.normal.uniform().map(|n| self.eye_normal(n));
        let uniform_surface = input.material.uniform().map(|m| lighting.surface(m));
        let reads_eye = lighting.reads_eye_position();
        for (i, &p) in input.positions.iter().enumerate() {
            // W stands for an eye position the equation does not read.
            let eye = if reads_eye { self.modelview * p } else { Vec4::W };
            let normal = uniform_normal.unwrap_or_else(|| self.eye_normal(input.normal.get(i)));
            let surface = uniform_surface.unwrap_or_else(|| lighting.surface(input.material.get(i)));
            let color = input.color.get(i);
            let varyings = out.varyings_mut(i);
            let front = lighting.shade(eye, normal, &surface.front, color);
            varyings[slot::COLOR..slot::COLOR + 4].copy_from_slice(&front.primary);
            varyings[slot::SECONDARY_COLOR..slot::SECONDARY_COLOR + 4].copy_from_slice(&front.secondary);
            if lighting.two_sided {
                let back = lighting.shade(eye, -normal, &surface.back, color);
                varyings[slot::BACK_COLOR..slot::BACK_COLOR + 4].copy_from_slice(&back.primary);
                varyings[slot::BACK_SECONDARY_COLOR..][..4].copy_from_slice(&back.secondary);
            }
        }
    }
}

impl VertexShader for FixedFunctionVertex {
    fn varyings_written(&self) -> usize {
        let mut n = slot::FOG + 1;
        if self.lighting.as_ref().is_some_and(|l| l.two_sided) {
            n = n.max(slot::BACK_SECONDARY_COLOR + 4);
        }
        if self.eye_varyings {
            n = n.max(slot::EYE_NORMAL + 3);
        }
        if self.texture_units_used > 0 {
            n = n.max(slot::TEXCOORD0 + 4 * self.texture_units_used);
        }
        if self.point_attenuation.is_some() {
            n = MAX_VARYINGS;
        }
        n
    }

    /// The batch form of [`shade`](Self::shade), attribute by attribute: a uniform
    /// attribute's contribution is worked out once; the arithmetic per vertex is
    /// `shade`'s, so the varyings are the same bit for bit.
    fn shade_batch(&self, input: &VertexBatch, out: &mut ShadedBatch) {
        out.reset(input.len(), self.varyings_written());
        out.positions.extend(input.positions.iter().map(|&p| self.modelview_projection * p));
        if let Some(lighting) = &self.lighting {
            self.light_batch(lighting, input, out);
        } else {
            for i in 0..input.len() {
                let varyings = out.varyings_mut(i);
                varyings[slot::COLOR..slot::COLOR + 4].copy_from_slice(&input.color.get(i));
                varyings[slot::SECONDARY_COLOR..slot::SECONDARY_COLOR + 4]
                    .copy_from_slice(&input.secondary_color.get(i));
            }
        }
        if self.eye_varyings {
            let uniform_normal = input.normal.uniform().map(|n| self.eye_normal(n));
            for (i, &p) in input.positions.iter().enumerate() {
                let eye = self.modelview * p;
                let eye = if eye.w != 0.0 { eye.truncate() / eye.w } else { eye.truncate() };
                let normal = uniform_normal.unwrap_or_else(|| self.eye_normal(input.normal.get(i)));
                let varyings = out.varyings_mut(i);
                varyings[slot::EYE_POSITION..slot::EYE_POSITION + 3].copy_from_slice(&eye.to_array());
                varyings[slot::EYE_NORMAL..slot::EYE_NORMAL + 3].copy_from_slice(&normal.to_array());
            }
        }
        for (i, &p) in input.positions.iter().enumerate() {
            out.varyings_mut(i)[slot::FOG] = match self.fog_depth_row {
                Some(row) => row.dot(p).abs(),
                None => input.fog_coord.get(i),
            };
        }
        for unit in 0..self.texture_units_used {
            let coords = &input.texcoords[unit];
            let Some(generation) = &self.texgen[unit] else {
                let matrix = self.texture_matrices[unit];
                let uniform = coords.uniform().map(|t| matrix * Vec4::from_array(t));
                for i in 0..input.len() {
                    let tc = uniform.unwrap_or_else(|| matrix * Vec4::from_array(coords.get(i)));
                    out.varyings_mut(i)[slot::TEXCOORD0 + 4 * unit..][..4].copy_from_slice(&tc.to_array());
                }
                continue;
            };
            let uniform_normal =
                input.normal.uniform().filter(|_| generation.reads_normal()).map(|n| self.texgen_normal(n));
            let matrix = self.texgen_matrix(unit);
            for (i, &p) in input.positions.iter().enumerate() {
                let normal = || uniform_normal.unwrap_or_else(|| self.texgen_normal(input.normal.get(i)));
                let tc = self.generated_texcoord(generation, matrix, coords.get(i), p, normal);
                out.varyings_mut(i)[slot::TEXCOORD0 + 4 * unit..][..4].copy_from_slice(&tc.to_array());
            }
        }
        if let Some(attenuation) = &self.point_attenuation {
            for (i, &p) in input.positions.iter().enumerate() {
                out.varyings_mut(i)[slot::POINT_SIZE] = attenuation.derived_size(p);
            }
        }
    }

    fn shade(&self, v: &ObjectVertex) -> ClipVertex {
        let mut varyings = [0.0; MAX_VARYINGS];
        if let Some(lighting) = &self.lighting {
            self.light(lighting, v, &mut varyings);
        } else {
            varyings[slot::COLOR..slot::COLOR + 4].copy_from_slice(&v.color);
            varyings[slot::SECONDARY_COLOR..slot::SECONDARY_COLOR + 4].copy_from_slice(&v.secondary_color);
        }
        if self.eye_varyings {
            let eye = self.modelview * v.position;
            let eye = if eye.w != 0.0 { eye.truncate() / eye.w } else { eye.truncate() };
            varyings[slot::EYE_POSITION..slot::EYE_POSITION + 3].copy_from_slice(&eye.to_array());
            let normal = self.eye_normal(v.normal);
            varyings[slot::EYE_NORMAL..slot::EYE_NORMAL + 3].copy_from_slice(&normal.to_array());
        }
        varyings[slot::FOG] = match self.fog_depth_row {
            Some(row) => row.dot(v.position).abs(),
            None => v.fog_coord,
        };
        for unit in 0..self.texture_units_used {
            let tc = match &self.texgen[unit] {
                None => self.texture_matrices[unit] * Vec4::from_array(v.texcoords[unit]),
                Some(generation) => {
                    let normal = || self.texgen_normal(v.normal);
                    let matrix = self.texgen_matrix(unit);
                    self.generated_texcoord(generation, matrix, v.texcoords[unit], v.position, normal)
                }
            };
            varyings[slot::TEXCOORD0 + 4 * unit..][..4].copy_from_slice(&tc.to_array());
        }
        if let Some(attenuation) = &self.point_attenuation {
            varyings[slot::POINT_SIZE] = attenuation.derived_size(v.position);
        }
        ClipVertex { position: self.modelview_projection * v.position, varyings, edge_flag: v.edge_flag }
    }
}

/// Runs `shader` over `input`, writing into `output` (reused across draws).
pub fn run(shader: &impl VertexShader, input: &VertexBatch, output: &mut ShadedBatch) {
    shader.shade_batch(input, output);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stage(modelview: Mat4, scaling: NormalScaling) -> FixedFunctionVertex {
        FixedFunctionVertex {
            modelview_projection: modelview,
            texture_matrices: [Mat4::IDENTITY; MAX_TEXTURE_UNITS],
            texgen: [None; MAX_TEXTURE_UNITS],
            texture_units_used: 0,
            normal_matrix: crate::transform::normal_matrix(modelview),
            normal_scaling: scaling,
            point_attenuation: None,
            fog_depth_row: None,
            modelview,
            lighting: None,
            eye_varyings: false,
        }
    }

    #[test]
    fn fog_distance_is_the_eye_depth_or_the_fog_coordinate() {
        let modelview = Mat4::from_translation(Vec3::new(1.0, 2.0, -6.0)) * Mat4::from_rotation_y(0.5);
        let v = ObjectVertex {
            position: Vec4::new(0.5, -1.0, 2.0, 1.0),
            color: [1.0; 4],
            secondary_color: [0.0; 4],
            normal: [0.0, 0.0, 1.0],
            texcoords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            fog_coord: -3.5,
            edge_flag: true,
            material: 0,
        };
        let mut depth = stage(modelview, NormalScaling::None);
        depth.fog_depth_row = Some(modelview.row(2));
        let z_eye = (modelview * v.position).z;
        assert!((depth.shade(&v).varyings[slot::FOG] - z_eye.abs()).abs() < 1e-5);
        // GL 2.1 §3.10 uses the fog coordinate as it is (Mesa takes its absolute value).
        assert_eq!(stage(modelview, NormalScaling::None).shade(&v).varyings[slot::FOG], -3.5);
    }

    #[test]
    fn point_sizes_attenuate_with_the_eye_distance() {
        let att = PointAttenuation {
            modelview: Mat4::from_translation(Vec3::new(0.0, 0.0, -4.0)),
            size: 16.0,
            coefficients: [0.0, 0.0, 1.0],
            min: 1.0,
            max: 10.0,
        };
        // d = 4 → 16 / 4; d = 5 (3-4-5 off the axis) → 16 / 5; near → clamped to max.
        assert!((att.derived_size(Vec4::new(0.0, 0.0, 0.0, 1.0)) - 4.0).abs() < 1e-5);
        assert!((att.derived_size(Vec4::new(3.0, 0.0, 0.0, 1.0)) - 3.2).abs() < 1e-5);
        assert_eq!(att.derived_size(Vec4::new(0.0, 0.0, 3.5, 1.0)), 10.0);
        assert_eq!(att.derived_size(Vec4::new(0.0, 0.0, -40.0, 1.0)), 1.0);
        let zero = PointAttenuation { coefficients: [0.0, 0.0, 0.0], ..att };
        assert_eq!(zero.derived_size(Vec4::W), 10.0);
        let stage = FixedFunctionVertex {
            point_attenuation: Some(att),
            ..stage(Mat4::IDENTITY, NormalScaling::None)
        };
        let v = ObjectVertex {
            position: Vec4::W,
            color: [1.0; 4],
            secondary_color: [0.0; 4],
            normal: [0.0, 0.0, 1.0],
            texcoords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            fog_coord: 0.0,
            edge_flag: true,
            material: 0,
        };
        assert!((stage.shade(&v).varyings[slot::POINT_SIZE] - 4.0).abs() < 1e-5);
    }

    #[test]
    fn two_sided_lighting_writes_back_colours_that_selection_copies_over() {
        use crate::state::lighting::{Light, LightModel, Material, Tracked};
        let model = LightModel { two_side: true, ambient: [0.0; 4], ..LightModel::default() };
        let front =
            Material { ambient: [0.0, 0.0, 0.0, 1.0], diffuse: [1.0, 0.0, 0.0, 1.0], ..Material::default() };
        let back = Material { diffuse: [0.0, 1.0, 0.0, 0.5], ..front };
        let lighting = Lighting::new([Light::initial(0)], &model, [Tracked::default(); 2], &[[front, back]]);
        let stage =
            FixedFunctionVertex { lighting: Some(lighting), ..stage(Mat4::IDENTITY, NormalScaling::None) };
        // The normal faces away from light 0 (along +z): the front is dark, the back
        // (reversed normal, back material) lit.
        let v = ObjectVertex {
            position: Vec4::new(0.0, 0.0, -2.0, 1.0),
            color: [1.0; 4],
            secondary_color: [0.0; 4],
            normal: [0.0, 0.0, -1.0],
            texcoords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            fog_coord: 0.0,
            edge_flag: true,
            material: 0,
        };
        let mut varyings = stage.shade(&v).varyings;
        assert_eq!(varyings[slot::COLOR..slot::COLOR + 4], [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(varyings[slot::BACK_COLOR..slot::BACK_COLOR + 4], [0.0, 1.0, 0.0, 0.5]);
        use_back_colors(&mut varyings);
        assert_eq!(varyings[slot::COLOR..slot::COLOR + 8], [0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0]);
    }

    fn object_vertex(i: usize) -> ObjectVertex {
        let f = i as f32;
        ObjectVertex {
            position: Vec4::new(0.3 * f - 1.0, (0.7 * f).sin(), -2.0 - 0.1 * f, 1.0 + 0.01 * f),
            color: [0.1 * f % 1.0, 0.5, 0.25 * f % 1.0, 0.75],
            secondary_color: [0.0, 0.2, 0.4, 1.0],
            normal: [(0.3 * f).cos(), (0.3 * f).sin(), 0.5],
            texcoords: [[0.5 * f, 1.0 - f, 0.25, 1.0]; MAX_TEXTURE_UNITS],
            fog_coord: 0.5 * f,
            edge_flag: i % 3 != 1,
            material: (i % 2) as u32,
        }
    }

    #[test]
    fn a_batch_keeps_unchanged_attributes_uniform() {
        let mut vertices: Vec<ObjectVertex> = (0..5).map(object_vertex).collect();
        for v in &mut vertices {
            v.color = [0.5; 4];
        }
        vertices[3].normal = [-0.0, 0.0, 1.0];
        let batch = VertexBatch::from_vertices(&vertices);
        assert_eq!(batch.color.uniform(), Some([0.5; 4]));
        assert!(batch.normal.varies() && batch.edge_flag.varies());
        for (i, v) in vertices.iter().enumerate() {
            assert_eq!(batch.vertex(i), *v);
        }
        // −0 differs from 0: the batch compares bits.
        let mut zeros = [object_vertex(0); 2];
        zeros[1].fog_coord = -zeros[0].fog_coord;
        assert!(VertexBatch::from_vertices(&zeros).fog_coord.varies());
    }

    /// Every vertex of the batch path equals the per-vertex path, bit for bit.
    fn assert_batch_matches(stage: &FixedFunctionVertex, vertices: &[ObjectVertex]) {
        let batch = VertexBatch::from_vertices(vertices);
        let mut out = ShadedBatch::default();
        stage.shade_batch(&batch, &mut out);
        assert_eq!(out.len(), vertices.len());
        for (i, v) in vertices.iter().enumerate() {
            let expected = stage.shade(v);
            assert_eq!(
                out.positions[i].to_array().map(f32::to_bits),
                expected.position.to_array().map(f32::to_bits)
            );
            assert_eq!(
                out.full_varyings(i).map(f32::to_bits),
                expected.varyings.map(f32::to_bits),
                "vertex {i}"
            );
        }
    }

    #[test]
    fn the_batch_path_shades_as_the_vertex_path_bit_for_bit() {
        use crate::state::lighting::{ColorMaterialMode, Light, LightModel, Material, Tracked};
        let modelview = Mat4::from_translation(Vec3::new(0.5, -1.0, -3.0)) * Mat4::from_rotation_x(0.4);
        let base = FixedFunctionVertex {
            modelview_projection: crate::transform::frustum_f32(-0.5, 0.5, -0.4, 0.4, 0.5, 20.0) * modelview,
            texture_units_used: 2,
            fog_depth_row: Some(modelview.row(2)),
            ..stage(modelview, NormalScaling::Normalize)
        };
        let sun = Light { position: Vec4::new(1.0, 1.0, 2.0, 0.0), ..Light::initial(0) };
        let lamp = Light {
            position: Vec4::new(0.0, 2.0, 0.0, 1.0),
            attenuation: [1.0, 0.1, 0.01],
            spot_cutoff: 60.0,
            spot_direction: Vec3::new(0.0, -1.0, -0.5),
            ..Light::initial(1)
        };
        let shiny = Material { specular: [0.5; 4], shininess: 32.0, ..Material::default() };
        let dull = Material { diffuse: [0.2, 0.9, 0.3, 0.5], ..Material::default() };
        let materials = [[shiny, dull], [dull, shiny]];
        let two_sided = LightModel { two_side: true, local_viewer: true, ..LightModel::default() };
        let tracked = [ColorMaterialMode::AmbientAndDiffuse.tracked(), Tracked::default()];
        let lightings = [
            Lighting::new([sun], &LightModel::default(), [Tracked::default(); 2], &materials[..1]),
            Lighting::new([sun, lamp], &two_sided, tracked, &materials),
        ];
        let mut vertices: Vec<ObjectVertex> = (0..12).map(object_vertex).collect();
        let uniform: Vec<ObjectVertex> =
            vertices.iter().map(|v| ObjectVertex { normal: [0.0, 0.6, 0.8], material: 0, ..*v }).collect();
        assert_batch_matches(&base, &vertices);
        assert_batch_matches(&FixedFunctionVertex { eye_varyings: true, ..base.clone() }, &vertices);
        for lighting in lightings {
            let lit = FixedFunctionVertex { lighting: Some(lighting), ..base.clone() };
            assert_batch_matches(&lit, &vertices);
            assert_batch_matches(&lit, &uniform);
        }
        let attenuation =
            PointAttenuation { modelview, size: 8.0, coefficients: [1.0, 0.5, 0.1], min: 1.0, max: 32.0 };
        vertices.truncate(1);
        let points =
            FixedFunctionVertex { point_attenuation: Some(attenuation), fog_depth_row: None, ..base };
        assert_batch_matches(&points, &vertices);
    }

    #[test]
    fn the_batch_path_generates_texture_coordinates_as_the_vertex_path() {
        use super::super::texgen::GenFunc::*;
        let modelview = Mat4::from_translation(Vec3::new(0.5, -1.0, -3.0)) * Mat4::from_rotation_x(0.4);
        let texgen = [
            TexGen::new([
                Some(SphereMap),
                Some(SphereMap),
                Some(ObjectLinear(Vec4::new(1.0, 0.5, 0.0, 0.25))),
                Some(EyeLinear(Vec4::new(0.0, 1.0, -1.0, 2.0))),
            ]),
            TexGen::new([Some(ReflectionMap), Some(NormalMap), Some(ReflectionMap), None]),
            // Generation on a unit past `texture_units_used` is never read.
            TexGen::new([Some(NormalMap), None, None, None]),
        ];
        let mut texture_matrices = [Mat4::IDENTITY; MAX_TEXTURE_UNITS];
        texture_matrices[1] = Mat4::from_scale(Vec3::new(2.0, 0.5, 1.0)) * Mat4::from_rotation_z(0.3);
        let vertices: Vec<ObjectVertex> = (0..9).map(object_vertex).collect();
        let uniform: Vec<ObjectVertex> =
            vertices.iter().map(|v| ObjectVertex { normal: [0.0, 0.6, 0.8], ..*v }).collect();
        // A zero normal under GL_NORMALIZE and a vertex at the eye: NaN, the same NaN.
        let mut degenerate = uniform.clone();
        degenerate[0].normal = [0.0; 3];
        degenerate[1].position = modelview.inverse() * Vec4::W;
        for scaling in [NormalScaling::None, NormalScaling::Rescale(0.5), NormalScaling::Normalize] {
            let mut generation = [None; MAX_TEXTURE_UNITS];
            generation[..3].copy_from_slice(&texgen);
            let stage = FixedFunctionVertex {
                texture_units_used: 2,
                texture_matrices,
                texgen: generation,
                ..stage(modelview, scaling)
            };
            assert_batch_matches(&stage, &vertices);
            assert_batch_matches(&stage, &uniform);
            assert_batch_matches(&stage, &degenerate);
            // Generation replaces the attribute: unit 0's s is no longer the vertex's.
            let shaded = stage.shade(&vertices[2]);
            assert_ne!(shaded.varyings[slot::TEXCOORD0], vertices[2].texcoords[0][0]);
        }
    }

    #[test]
    fn normals_stay_perpendicular_under_non_uniform_scale() {
        // The plane x + y = 0 has normal (1, 1, 0) and tangent (1, −1, 0).
        let m = Mat4::from_scale(Vec3::new(2.0, 1.0, 1.0));
        let n = stage(m, NormalScaling::None).eye_normal([1.0, 1.0, 0.0]);
        let tangent = m.transform_vector3(Vec3::new(1.0, -1.0, 0.0));
        assert!(n.dot(tangent).abs() < 1e-6);
        let unit = stage(m, NormalScaling::Normalize).eye_normal([1.0, 1.0, 0.0]);
        assert!((unit.length() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn rescale_restores_unit_length_under_uniform_scale() {
        let m = Mat4::from_scale(Vec3::splat(4.0)) * Mat4::from_rotation_y(0.7);
        let factor = crate::transform::rescale_normal_factor(m);
        let n = stage(m, NormalScaling::Rescale(factor)).eye_normal([0.0, 0.0, 1.0]);
        assert!((n.length() - 1.0).abs() < 1e-5, "{n}");
        let raw = stage(m, NormalScaling::None).eye_normal([0.0, 0.0, 1.0]);
        assert!((raw.length() - 0.25).abs() < 1e-5);
    }
}
