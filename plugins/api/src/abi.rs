//! The `#[repr(C)]` data and `extern "C"` function types that cross the plugin boundary.

use std::ffi::c_void;

use crate::guard::ErrorBuf;

/// A borrowed UTF-8 string: pointer and length in bytes, no terminating NUL. Null with length 0
/// is the empty string.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct StrRef {
    pub ptr: *const u8,
    pub len: usize,
}

impl StrRef {
    /// The empty string.
    pub const EMPTY: StrRef = StrRef { ptr: std::ptr::null(), len: 0 };

    /// Borrows `s`; the caller keeps `s` alive as long as the `StrRef` is read.
    pub const fn new(s: &str) -> StrRef {
        StrRef { ptr: s.as_ptr(), len: s.len() }
    }

    /// The string, or `None` when it is not valid UTF-8 (or null with a non-zero length).
    ///
    /// # Safety
    /// `ptr` must point to `len` readable bytes that outlive `'a` (or be null with `len == 0`).
    pub unsafe fn as_str<'a>(&self) -> Option<&'a str> {
        if self.len == 0 {
            return Some("");
        }
        if self.ptr.is_null() {
            return None;
        }
        // SAFETY: the caller vouches for `len` readable bytes at `ptr`.
        let bytes = unsafe { std::slice::from_raw_parts(self.ptr, self.len) };
        std::str::from_utf8(bytes).ok()
    }
}

/// `Setting::kind` of a numeric setting: read `number`.
pub const SETTING_NUMBER: u32 = 0;
/// `Setting::kind` of a word setting: read `word`.
pub const SETTING_WORD: u32 = 1;

/// One `key = value` setting from the scenario's `plugin NAME { ... }` block. Numbers are in SI
/// units. Valid only during the `create` call: a plugin copies what it keeps.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Setting {
    pub key: StrRef,
    /// [`SETTING_NUMBER`] or [`SETTING_WORD`].
    pub kind: u32,
    pub number: f64,
    pub word: StrRef,
}

/// What the host tells a plugin about the simulation at creation. Append-only (see the crate
/// docs): `size` is the size of the struct as the host built it.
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
    };
}

/// How a boundary model wants its particles laid out and which terms it contributes; written by
/// the plugin's `layout` function.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayoutC {
    /// Layers of boundary particles behind every wall surface.
    pub layers: u32,
    /// Depth of the first layer behind the wall surface, in units of Δp.
    pub first_layer_depth: f64,
    /// 1 when boundary particles take part in the continuity and pressure sums and have their
    /// density evolved (the dynamic model), else 0.
    pub joins_sums: u32,
    /// 1 when the model applies a wall force per fluid–boundary pair (`wall_acceleration`), else 0.
    pub pair_forces: u32,
    /// Largest perpendicular distance |r⊥|, in units of h, at which the pair force is non-zero.
    pub force_range: f64,
}

/// A batch of fluid–boundary pairs for `wall_acceleration`: `n` pairs, structure of arrays.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct PairBatch {
    pub n: usize,
    /// |r⊥| ≥ 0 [m]: distance of the fluid particle along the boundary particle's normal n̂_k.
    pub perpendicular: *const f64,
    /// |x| ≥ 0 [m]: distance of the fluid particle along the wall, tangential to n̂_k.
    pub tangential: *const f64,
}

/// `create(settings, n_settings, env, handle_out, err) -> status`: validate the settings, build
/// the immutable state and write its handle to `*handle_out`.
pub type CreateFn = unsafe extern "C" fn(
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
) -> i32;

/// `destroy(handle)`: free the state made by `create`. Called once, after every other call.
pub type DestroyFn = unsafe extern "C" fn(handle: *mut c_void);

/// Equation of state: `pressure(handle, density, pressure_out, n, err) -> status`, for `n`
/// densities [kg/m³] into `n` pressures [Pa].
pub type PressureFn = unsafe extern "C" fn(
    handle: *const c_void,
    density: *const f64,
    pressure_out: *mut f64,
    n: usize,
    err: *mut ErrorBuf,
) -> i32;

/// Boundary model: `layout(handle, out, err) -> status`, what the model needs from the host.
pub type LayoutFn = unsafe extern "C" fn(handle: *const c_void, out: *mut BoundaryLayoutC, err: *mut ErrorBuf) -> i32;

/// Boundary model: `wall_acceleration(handle, batch, accel_out, err) -> status`. `accel_out[i]`
/// is the magnitude [m/s²] of the acceleration of the fluid particle of pair `i` along n̂_k.
pub type WallAccelerationFn = unsafe extern "C" fn(
    handle: *const c_void,
    batch: *const PairBatch,
    accel_out: *mut f64,
    err: *mut ErrorBuf,
) -> i32;

/// What a plugin is and which functions it provides. Static data in the plugin, returned by
/// [`DESCRIPTOR_SYMBOL`](crate::DESCRIPTOR_SYMBOL).
///
/// Append-only: new fields go at the end, and `size` says how much of the struct the plugin was
/// built with. Build one with `..PluginDescriptor::EMPTY` so that a rebuild against a newer API
/// fills the new fields with their "absent" value.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct PluginDescriptor {
    /// [`ABI_VERSION`](crate::ABI_VERSION) the plugin was built with.
    pub abi_version: u32,
    /// `size_of::<PluginDescriptor>()` as the plugin was built.
    pub size: u32,
    /// [`ROLE_BOUNDARY`](crate::ROLE_BOUNDARY) or [`ROLE_EOS`](crate::ROLE_EOS).
    pub role: u32,
    /// The plugin's name, as in its file name `sphwave_{role}_{name}` and in scenarios.
    pub name: StrRef,
    /// One line for humans.
    pub description: StrRef,
    pub create: Option<CreateFn>,
    pub destroy: Option<DestroyFn>,
    /// Equations of state only.
    pub pressure: Option<PressureFn>,
    /// Boundary models only.
    pub layout: Option<LayoutFn>,
    /// Boundary models that apply pair forces only.
    pub wall_acceleration: Option<WallAccelerationFn>,
    /// Retired: once a boundary model's images across a symmetry plane. Symmetry planes are now
    /// the host's own geometry (a reflection), so nothing fills this slot and a plugin that does
    /// is refused with the reason. Kept so that the fields after it stay where they are.
    pub retired_images: Option<unsafe extern "C" fn()>,
    /// The keys `create` accepts (`setting_key_count` strings, static data), so that the host can
    /// check a scenario's `plugin NAME { ... }` block, and point at a misspelt key with a "did you
    /// mean", before it creates anything. Appended after `retired_images`: null and 0 (absent) in a
    /// plugin whose `size` does not cover them; the host then learns of an unknown key only from
    /// `create`'s message.
    pub setting_keys: *const StrRef,
    pub setting_key_count: usize,
}

// SAFETY: a descriptor is immutable static data; its pointers refer to static strings and its
// functions are callable from any thread by the ABI's rules.
unsafe impl Sync for PluginDescriptor {}
// SAFETY: as above.
unsafe impl Send for PluginDescriptor {}

impl PluginDescriptor {
    /// This build's version and size, no role, no name and no functions.
    pub const EMPTY: PluginDescriptor = PluginDescriptor {
        abi_version: crate::ABI_VERSION,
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
