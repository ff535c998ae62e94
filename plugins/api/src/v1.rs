//! ABI version 1, frozen: the structs and function types exactly as version 1 laid them out, so
//! that the host keeps loading plugins built against it (and `include/sphwave_plugin_v1.h` is
//! generated from this file). Nothing here changes again; `layout.rs` pins every offset.
//!
//! The host adapts a version-1 plugin by building these structs for its calls. New plugins are
//! built against the current version (`abi.rs`).

use std::ffi::c_void;

use crate::guard::ErrorBuf;
use crate::str_ref::StrRef;

/// The version these structs belong to.
pub const ABI_VERSION: u32 = 1;

/// Version 1's setting: no size; the host's array is of exactly this struct.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Setting {
    pub key: StrRef,
    /// `SETTING_NUMBER` or `SETTING_WORD`.
    pub kind: u32,
    pub number: f64,
    pub word: StrRef,
}

/// Version 1's environment (the same fields as version 2's).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Environment {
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
}

/// Version 1's boundary layout: no size, no ghost state.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayoutC {
    /// Layers of boundary particles behind every wall surface.
    pub layers: u32,
    /// Depth of the first layer behind the wall surface, in units of Δp.
    pub first_layer_depth: f64,
    /// 1 when boundary particles join the continuity and pressure sums, else 0.
    pub joins_sums: u32,
    /// 1 when the model applies a wall force per fluid–boundary pair, else 0.
    pub pair_forces: u32,
    /// Largest |r⊥|, in units of h, at which the pair force is non-zero.
    pub force_range: f64,
}

/// Version 1's pair batch: no size.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct PairBatch {
    pub n: usize,
    /// |r⊥| ≥ 0 [m].
    pub perpendicular: *const f64,
    /// |x| ≥ 0 [m].
    pub tangential: *const f64,
}

/// Version 1's `create`.
pub type CreateFn = Option<
    unsafe extern "C" fn(
        settings: *const Setting,
        n_settings: usize,
        env: *const Environment,
        handle_out: *mut *mut c_void,
        err: *mut ErrorBuf,
    ) -> i32,
>;

/// Version 1's `destroy`.
pub type DestroyFn = Option<unsafe extern "C" fn(handle: *mut c_void)>;

/// Version 1's `pressure`.
pub type PressureFn = Option<
    unsafe extern "C" fn(
        handle: *const c_void,
        density: *const f64,
        pressure_out: *mut f64,
        n: usize,
        err: *mut ErrorBuf,
    ) -> i32,
>;

/// Version 1's `layout`.
pub type LayoutFn =
    Option<unsafe extern "C" fn(handle: *const c_void, out: *mut BoundaryLayoutC, err: *mut ErrorBuf) -> i32>;

/// Version 1's `wall_acceleration`.
pub type WallAccelerationFn = Option<
    unsafe extern "C" fn(
        handle: *const c_void,
        batch: *const PairBatch,
        accel_out: *mut f64,
        err: *mut ErrorBuf,
    ) -> i32,
>;

/// Version 1's descriptor: `abi_version` and `size` first, then the functions; `setting_keys`
/// was appended within version 1, so a version-1 plugin's `size` may end before it.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct PluginDescriptor {
    pub abi_version: u32,
    pub size: u32,
    pub role: u32,
    pub name: StrRef,
    pub description: StrRef,
    pub create: CreateFn,
    pub destroy: DestroyFn,
    pub pressure: PressureFn,
    pub layout: LayoutFn,
    pub wall_acceleration: WallAccelerationFn,
    /// Retired within version 1 (images across a symmetry plane); a plugin that fills it is
    /// refused.
    pub retired_images: Option<unsafe extern "C" fn()>,
    pub setting_keys: *const StrRef,
    pub setting_key_count: usize,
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
    retired_images,
    setting_keys,
    setting_key_count,
});

// SAFETY: a descriptor is immutable static data of a never-unloaded library.
unsafe impl Sync for PluginDescriptor {}
// SAFETY: as above.
unsafe impl Send for PluginDescriptor {}

impl PluginDescriptor {
    /// Every field absent, version 1's version and size: what the host reads a descriptor over.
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
        retired_images: None,
        setting_keys: std::ptr::null(),
        setting_key_count: 0,
    };
}
