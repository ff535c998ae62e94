//! The `#[repr(C)]` data and `extern "C"` function types of ABI version 2, the version this crate
//! builds plugins for. `include/sphwave_plugin.h` is generated from this file (with
//! `str_ref.rs`, `codes.rs` and `guard.rs`); version 1's frozen copy is in `v1.rs`.
//!
//! Every struct that may grow starts with its `size: u32` (the descriptor with its fixed 8-byte
//! header, `abi_version` then `size`) and is read with whole fields only (`append_only.rs`).
//! Every function type is nullable (an `Option`, a plain function pointer in C): null is "absent".

use std::ffi::c_void;

use crate::guard::ErrorBuf;
use crate::str_ref::StrRef;

/// ABI version; a plugin built against a version the host does not read is refused before any
/// other symbol is read.
pub const ABI_VERSION: u32 = 2;

/// One `key = value` setting from the scenario's `plugin NAME { ... }` block. Numbers are in SI
/// units. Valid only during the `create` call: a plugin copies what it keeps. The host passes an
/// array of them whose elements lie `size` bytes apart (the `size` of the first, the same in all).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Setting {
    /// `size_of::<Setting>()` as the host built it.
    pub size: u32,
    /// [`SETTING_NUMBER`](crate::SETTING_NUMBER) or [`SETTING_WORD`](crate::SETTING_WORD).
    pub kind: u32,
    pub key: StrRef,
    pub number: f64,
    pub word: StrRef,
}
crate::append_only!(Setting { size, kind, key, number, word });

impl Setting {
    /// An empty key with a NaN number: what a reader starts from.
    pub const EMPTY: Setting = Setting {
        size: std::mem::size_of::<Setting>() as u32,
        kind: crate::SETTING_NUMBER,
        key: StrRef::EMPTY,
        number: f64::NAN,
        word: StrRef::EMPTY,
    };
}

/// What the host tells a plugin about the simulation at creation.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Environment {
    /// `size_of::<Environment>()` as the host built it.
    pub size: u32,
    /// Space dimension: 2 or 3.
    pub dimension: u32,
    /// Reference density ρ0 [kg/m³].
    pub density: f64,
    /// Numerical sound speed c_s [m/s].
    pub sound_speed: f64,
    /// Initial particle spacing Δp [m].
    pub spacing: f64,
    /// Smoothing length h [m].
    pub smoothing_length: f64,
    /// Dynamic viscosity μ [Pa s].
    pub viscosity: f64,
    /// Gravity g [m/s²], `[x, y, z]` (y = 0 in 2D: 2D scenes lie in the x–z plane): what a wall model needs to
    /// continue the hydrostatic pressure across a wall where the fluid gives no gradient.
    pub gravity: [f64; 3],
}
crate::append_only!(Environment {
    size,
    dimension,
    density,
    sound_speed,
    spacing,
    smoothing_length,
    viscosity,
    gravity
});

impl Environment {
    /// Every field absent: NaN numbers, dimension 0, `size` of this build.
    pub const EMPTY: Environment = Environment {
        size: std::mem::size_of::<Environment>() as u32,
        dimension: 0,
        density: f64::NAN,
        sound_speed: f64::NAN,
        spacing: f64::NAN,
        smoothing_length: f64::NAN,
        viscosity: f64::NAN,
        gravity: [f64::NAN; 3],
    };
}

/// How a boundary model wants its particles laid out and which terms it contributes. The host
/// passes one with its `size` and every field absent; the plugin's `layout` writes the whole
/// fields both know (the Rust macros also write the plugin's own `size`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayoutC {
    /// `size_of::<BoundaryLayoutC>()` as its writer was built.
    pub size: u32,
    /// Layers of boundary particles behind every wall surface.
    pub layers: u32,
    /// Depth of the first layer behind the wall surface, in units of Δp.
    pub first_layer_depth: f64,
    /// 1 when boundary particles take part in the continuity and pressure sums (the dynamic
    /// model and the mDBC family), else 0.
    pub joins_sums: u32,
    /// 1 when the model applies a wall force per fluid–boundary pair (`wall_acceleration`), else 0.
    pub pair_forces: u32,
    /// Largest perpendicular distance |r⊥|, in units of h, at which the pair force is non-zero.
    pub force_range: f64,
    /// 1 when the host sets each boundary particle's density every force evaluation from the
    /// model's `wall_density` (the mDBC family) instead of evolving it by continuity; needs
    /// `joins_sums = 1`. 0 (evolve by continuity) when absent.
    pub ghost_state: u32,
    /// With `ghost_state`: the share, 0 to 1, of the fluid's approach to the wall the boundary
    /// particles take, mirrored, in the fluid's pairs with them. Where the fluid at a particle's
    /// ghost node moves towards the wall (u = v_g − v_wall, u·n < 0), the particle moves at
    /// v_wall − s (u·n) n instead of v_wall: a fluid particle then closes in on the wall as
    /// on its own mirror image, and its density (so its pressure) rises twice as fast. 0 (the
    /// wall's own velocity) when absent. An f64 so that it lies past the padding after
    /// `ghost_state`, which the size of a struct written before it already counts.
    pub approach_mirror: f64,
}
crate::append_only!(BoundaryLayoutC {
    size,
    layers,
    first_layer_depth,
    joins_sums,
    pair_forces,
    force_range,
    ghost_state,
    approach_mirror
});

impl BoundaryLayoutC {
    /// Every field absent (no layers, NaN depths, no terms), `size` of this build. A plugin fills
    /// what it declares: `BoundaryLayoutC { layers: 2, ..BoundaryLayoutC::EMPTY }`.
    pub const EMPTY: BoundaryLayoutC = BoundaryLayoutC {
        size: std::mem::size_of::<BoundaryLayoutC>() as u32,
        layers: 0,
        first_layer_depth: f64::NAN,
        joins_sums: 0,
        pair_forces: 0,
        force_range: 0.0,
        ghost_state: 0,
        approach_mirror: 0.0,
    };
}

/// A batch of fluid–boundary pairs for `wall_acceleration`: `n` pairs, structure of arrays.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct PairBatch {
    /// `size_of::<PairBatch>()` as the host built it.
    pub size: u32,
    pub n: usize,
    /// |r⊥| ≥ 0 [m]: distance of the fluid particle along the boundary particle's normal n̂_k.
    pub perpendicular: *const f64,
    /// |x| ≥ 0 [m]: distance of the fluid particle along the wall, tangential to n̂_k.
    pub tangential: *const f64,
}
crate::append_only!(PairBatch { size, n, perpendicular, tangential });

impl PairBatch {
    /// No pairs, null arrays, `size` of this build.
    pub const EMPTY: PairBatch = PairBatch {
        size: std::mem::size_of::<PairBatch>() as u32,
        n: 0,
        perpendicular: std::ptr::null(),
        tangential: std::ptr::null(),
    };
}

/// What the host sampled at the ghost node of each of `n` boundary particles, for `wall_density`:
/// structure of arrays, vectors as `[x, y, z]` triples interleaved (`3 n` values, y = 0 in 2D: 2D scenes lie in the x–z plane).
/// The ghost node x_g is the boundary particle's position x_k mirrored across the wall surface
/// into the fluid; the sums run over the fluid particles j near x_g (docs/plugins.md).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct GhostBatch {
    /// `size_of::<GhostBatch>()` as the host built it.
    pub size: u32,
    pub n: usize,
    /// `n` Shepard densities Σ m_j W_gj / Σ V_j W_gj [kg/m³]; ρ0 where no fluid is near.
    pub shepard_density: *const f64,
    /// `n` first-order corrected densities ρ_g [kg/m³]; the Shepard density where the
    /// correction matrix is singular.
    pub corrected_density: *const f64,
    /// `3 n` components of the corrected density gradient ∇ρ_g [kg/m⁴]; zero where singular.
    pub density_gradient: *const f64,
    /// `n` kernel sums Σ_j V_j W_gj (≈ 1 with a full kernel support, 0 dry).
    pub kernel_sum: *const f64,
    /// `n` determinants of the (dim+1)×(dim+1) correction matrix A (dimensionless).
    pub determinant: *const f64,
    /// `3 n` components of x_k − x_g [m]: from the ghost node back to the boundary particle.
    pub wall_offset: *const f64,
    /// `3 n` components of x_g [m].
    pub ghost_position: *const f64,
    /// `3 n` components of the unit wall normal at the boundary particle, into the fluid.
    pub normal: *const f64,
    /// `3 n` components of the wall's velocity at the boundary particle [m/s].
    pub wall_velocity: *const f64,
}
crate::append_only!(GhostBatch {
    size,
    n,
    shepard_density,
    corrected_density,
    density_gradient,
    kernel_sum,
    determinant,
    wall_offset,
    ghost_position,
    normal,
    wall_velocity,
});

impl GhostBatch {
    /// No ghosts, null arrays, `size` of this build.
    pub const EMPTY: GhostBatch = GhostBatch {
        size: std::mem::size_of::<GhostBatch>() as u32,
        n: 0,
        shepard_density: std::ptr::null(),
        corrected_density: std::ptr::null(),
        density_gradient: std::ptr::null(),
        kernel_sum: std::ptr::null(),
        determinant: std::ptr::null(),
        wall_offset: std::ptr::null(),
        ghost_position: std::ptr::null(),
        normal: std::ptr::null(),
        wall_velocity: std::ptr::null(),
    };
}

/// `create(settings, n_settings, env, handle_out, err) -> status`: validate the settings, build
/// the immutable state and write its handle to `*handle_out`.
pub type CreateFn = Option<
    unsafe extern "C" fn(
        settings: *const Setting,
        n_settings: usize,
        env: *const Environment,
        handle_out: *mut *mut c_void,
        err: *mut ErrorBuf,
    ) -> i32,
>;

/// `destroy(handle)`: free the state made by `create`. Called once, after every other call.
pub type DestroyFn = Option<unsafe extern "C" fn(handle: *mut c_void)>;

/// Equation of state: `pressure(handle, density, pressure_out, n, err) -> status`, for `n`
/// densities [kg/m³] into `n` pressures [Pa].
pub type PressureFn = Option<
    unsafe extern "C" fn(
        handle: *const c_void,
        density: *const f64,
        pressure_out: *mut f64,
        n: usize,
        err: *mut ErrorBuf,
    ) -> i32,
>;

/// Boundary model: `layout(handle, out, err) -> status`, what the model needs from the host.
pub type LayoutFn =
    Option<unsafe extern "C" fn(handle: *const c_void, out: *mut BoundaryLayoutC, err: *mut ErrorBuf) -> i32>;

/// Boundary model: `wall_acceleration(handle, batch, accel_out, err) -> status`. `accel_out[i]`
/// is the magnitude [m/s²] of the acceleration of the fluid particle of pair `i` along n̂_k.
pub type WallAccelerationFn = Option<
    unsafe extern "C" fn(
        handle: *const c_void,
        batch: *const PairBatch,
        accel_out: *mut f64,
        err: *mut ErrorBuf,
    ) -> i32,
>;

/// Boundary model with `ghost_state`: `wall_density(handle, ghosts, density_out, err) -> status`.
/// `density_out[i]` is the density [kg/m³] the host gives boundary particle `i` of the batch.
pub type WallDensityFn = Option<
    unsafe extern "C" fn(
        handle: *const c_void,
        ghosts: *const GhostBatch,
        density_out: *mut f64,
        err: *mut ErrorBuf,
    ) -> i32,
>;

/// What a plugin is and which functions it provides. Static data in the plugin, returned by
/// [`DESCRIPTOR_SYMBOL`](crate::DESCRIPTOR_SYMBOL).
///
/// Its first 8 bytes, `abi_version` then `size`, are the same in every ABI version, so the host
/// can check both before it knows the layout of the rest. Append-only after that: build one with
/// `..PluginDescriptor::EMPTY` so that a rebuild against a newer API fills new fields with their
/// "absent" value.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct PluginDescriptor {
    /// [`ABI_VERSION`] the plugin was built with.
    pub abi_version: u32,
    /// `size_of::<PluginDescriptor>()` as the plugin was built.
    pub size: u32,
    /// [`ROLE_BOUNDARY`](crate::ROLE_BOUNDARY) or [`ROLE_EOS`](crate::ROLE_EOS).
    pub role: u32,
    /// The plugin's name, as in its file name `sphwave_{role}_{name}` and in scenarios.
    pub name: StrRef,
    /// One line for humans.
    pub description: StrRef,
    pub create: CreateFn,
    pub destroy: DestroyFn,
    /// Equations of state only.
    pub pressure: PressureFn,
    /// Boundary models only.
    pub layout: LayoutFn,
    /// Boundary models that apply pair forces only.
    pub wall_acceleration: WallAccelerationFn,
    /// The keys `create` accepts (`setting_key_count` strings, static data), so that the host can
    /// check a scenario's `plugin NAME { ... }` block, and point at a misspelt key with a "did you
    /// mean", before it creates anything. Null and 0 when the plugin does not say.
    pub setting_keys: *const StrRef,
    pub setting_key_count: usize,
    /// Boundary models with `ghost_state` only.
    pub wall_density: WallDensityFn,
}
crate::append_only!(PluginDescriptor {
    abi_version,
    size,
    role,
    name,
    description,
    create,
    destroy,
    pressure,
    layout,
    wall_acceleration,
    setting_keys,
    setting_key_count,
    wall_density,
});

// SAFETY: a descriptor is immutable static data; its pointers refer to static strings and its
// functions are callable from any thread by the ABI's rules.
unsafe impl Sync for PluginDescriptor {}
// SAFETY: as above.
unsafe impl Send for PluginDescriptor {}

impl PluginDescriptor {
    /// This build's version and size, no role, no name and no functions.
    pub const EMPTY: PluginDescriptor = PluginDescriptor {
        abi_version: ABI_VERSION,
        size: std::mem::size_of::<PluginDescriptor>() as u32,
        role: 0,
        name: StrRef::EMPTY,
        description: StrRef::EMPTY,
        create: None,
        destroy: None,
        pressure: None,
        layout: None,
        wall_acceleration: None,
        setting_keys: std::ptr::null(),
        setting_key_count: 0,
        wall_density: None,
    };
}
