//! Evaluator state (GL 2.1 §5.1, tables 6.29–6.30): the nine one-dimensional and nine
//! two-dimensional maps and the two map grids.
//!
//! A map is a Bézier curve or patch: its control points as `f32`s, `k` per point (`k`
//! is the target's component count, [`MapTarget::components`]), stored densely whatever
//! stride the application gave. A curve's points run `R_0 … R_{n−1}`; a patch's run with
//! v fastest, point (i, j) at `(i · vorder + j) · k` — the order `glGetMap(GL_COEFF)`
//! returns them in. Each map starts as the spec's initial one: order 1 over [0, 1], its
//! single point the target's initial value (table 6.29). The maps' coefficients, orders
//! and domains are in no attribute group; the grids (`glMapGrid`) are `GL_EVAL_BIT`
//! state with the map enables and `GL_AUTO_NORMAL`.

/// `GL_MAX_EVAL_ORDER`, Mesa's value (the spec asks for at least 8).
pub const MAX_EVAL_ORDER: usize = 30;

/// A map target, in both dimensions (`GL_MAP1_*` and `GL_MAP2_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapTarget {
    Vertex3,
    Vertex4,
    Index,
    Color4,
    Normal,
    TextureCoord1,
    TextureCoord2,
    TextureCoord3,
    TextureCoord4,
}

impl MapTarget {
    /// Every target, in the order of their enumerants (and of the map arrays).
    pub const ALL: [MapTarget; 9] = [
        MapTarget::Color4,
        MapTarget::Index,
        MapTarget::Normal,
        MapTarget::TextureCoord1,
        MapTarget::TextureCoord2,
        MapTarget::TextureCoord3,
        MapTarget::TextureCoord4,
        MapTarget::Vertex3,
        MapTarget::Vertex4,
    ];

    /// The index of this target's map in [`EvalState::map1`] / [`EvalState::map2`]:
    /// its enumerant minus `GL_MAP1_COLOR_4` (or `GL_MAP2_COLOR_4`).
    pub fn index(self) -> usize {
        Self::ALL.iter().position(|&t| t == self).unwrap_or(0)
    }

    /// `k`, the values per control point (§5.1, table 5.1).
    pub fn components(self) -> usize {
        match self {
            MapTarget::Index | MapTarget::TextureCoord1 => 1,
            MapTarget::TextureCoord2 => 2,
            MapTarget::Vertex3 | MapTarget::Normal | MapTarget::TextureCoord3 => 3,
            MapTarget::Vertex4 | MapTarget::Color4 | MapTarget::TextureCoord4 => 4,
        }
    }

    /// The single control point of the initial map (table 6.29).
    pub fn initial_point(self) -> &'static [f32] {
        match self {
            MapTarget::Vertex3 => &[0.0, 0.0, 0.0],
            MapTarget::Vertex4 => &[0.0, 0.0, 0.0, 1.0],
            MapTarget::Index => &[1.0],
            MapTarget::Color4 => &[1.0, 1.0, 1.0, 1.0],
            MapTarget::Normal => &[0.0, 0.0, 1.0],
            MapTarget::TextureCoord1 => &[0.0],
            MapTarget::TextureCoord2 => &[0.0, 0.0],
            MapTarget::TextureCoord3 => &[0.0, 0.0, 0.0],
            MapTarget::TextureCoord4 => &[0.0, 0.0, 0.0, 1.0],
        }
    }
}

/// A one-dimensional map (`glMap1`): a Bézier curve over [u1, u2].
#[derive(Debug, Clone, PartialEq)]
pub struct Map1 {
    pub u1: f32,
    pub u2: f32,
    pub order: usize,
    /// `order · k` values.
    pub points: Vec<f32>,
}

impl Map1 {
    fn initial(target: MapTarget) -> Self {
        Map1 { u1: 0.0, u2: 1.0, order: 1, points: target.initial_point().to_vec() }
    }
}

/// A two-dimensional map (`glMap2`): a Bézier patch over [u1, u2] × [v1, v2].
#[derive(Debug, Clone, PartialEq)]
pub struct Map2 {
    pub u1: f32,
    pub u2: f32,
    pub v1: f32,
    pub v2: f32,
    pub uorder: usize,
    pub vorder: usize,
    /// `uorder · vorder · k` values, v fastest.
    pub points: Vec<f32>,
}

impl Map2 {
    fn initial(target: MapTarget) -> Self {
        Map2 {
            u1: 0.0,
            u2: 1.0,
            v1: 0.0,
            v2: 1.0,
            uorder: 1,
            vorder: 1,
            points: target.initial_point().to_vec(),
        }
    }
}

/// `glMapGrid1` / `glMapGrid2` (§5.1), in the `GL_EVAL_BIT` group: n equal steps from
/// u1 to u2 (and m from v1 to v2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapGrids {
    pub grid1_segments: i32,
    pub grid1_domain: [f32; 2],
    pub grid2_segments: [i32; 2],
    /// u1, u2, v1, v2.
    pub grid2_domain: [f32; 4],
}

impl Default for MapGrids {
    /// Table 6.30: one segment over [0, 1] in each direction.
    fn default() -> Self {
        MapGrids {
            grid1_segments: 1,
            grid1_domain: [0.0, 1.0],
            grid2_segments: [1, 1],
            grid2_domain: [0.0, 1.0, 0.0, 1.0],
        }
    }
}

/// The evaluators of a context.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalState {
    /// Indexed by [`MapTarget::index`].
    pub map1: [Map1; 9],
    pub map2: [Map2; 9],
    pub grids: MapGrids,
}

impl Default for EvalState {
    fn default() -> Self {
        EvalState {
            map1: MapTarget::ALL.map(Map1::initial),
            map2: MapTarget::ALL.map(Map2::initial),
            grids: MapGrids::default(),
        }
    }
}

impl EvalState {
    pub fn map1(&self, target: MapTarget) -> &Map1 {
        &self.map1[target.index()]
    }

    pub fn map2(&self, target: MapTarget) -> &Map2 {
        &self.map2[target.index()]
    }
}
