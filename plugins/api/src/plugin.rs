//! Declaring a plugin from plain Rust: implement [`EquationOfState`] or [`BoundaryModel`] for the
//! plugin's immutable state and call [`eos_plugin!`](crate::eos_plugin) or
//! [`boundary_plugin!`](crate::boundary_plugin) once. The macro writes the `extern "C"` functions
//! (each one call of a generic helper below, under the panic [`guard`]), the `DESCRIPTOR` static
//! and the two entry symbols ([`export_plugin!`](crate::export_plugin)).
//!
//! The helpers are public so that the macros can name them; a plugin has no need to call them.

use std::ffi::c_void;

use crate::abi::{BoundaryLayoutC, Environment, GhostBatch, PairBatch, Setting};
use crate::append_only::{read_whole_fields, write_whole_fields};
use crate::export::{destroy_handle, handle_ref};
use crate::ghost::GhostView;
use crate::guard::{guard, input, output, ErrorBuf, Failure};
use crate::settings::{create, Settings};

/// The state of an equation-of-state plugin, immutable once built.
pub trait EquationOfState: Sized + Send + Sync + 'static {
    /// Builds the state from the scenario's settings and the host's environment.
    fn new(settings: &Settings, env: &Environment) -> Result<Self, Failure>;

    /// The pressure [Pa] at `density` [kg/m³].
    fn pressure(&self, density: f64) -> f64;

    /// The pressures of a batch: `out[i]` for `density[i]` (the slices have the same length).
    /// By default [`pressure`](Self::pressure) of each density.
    fn pressure_batch(&self, density: &[f64], out: &mut [f64]) {
        for (p, &rho) in out.iter_mut().zip(density) {
            *p = self.pressure(rho);
        }
    }
}

/// The state of a boundary-model plugin, immutable once built.
pub trait BoundaryModel: Sized + Send + Sync + 'static {
    /// Whether the model exports `wall_acceleration` (and so overrides
    /// [`wall_acceleration`](Self::wall_acceleration)); `false` by default.
    const PAIR_FORCES: bool = false;

    /// Builds the state from the scenario's settings and the host's environment.
    fn new(settings: &Settings, env: &Environment) -> Result<Self, Failure>;

    /// How the model wants its particles laid out and which terms it contributes.
    fn layout(&self) -> BoundaryLayoutC;

    /// The accelerations [m/s²] along n̂_k of a batch of fluid–boundary pairs, `out[i]` for
    /// `perpendicular[i]` = |r⊥| and `tangential[i]` = |x| [m] (the slices have the same length).
    /// Called only when [`PAIR_FORCES`](Self::PAIR_FORCES) is `true`.
    fn wall_acceleration(&self, perpendicular: &[f64], tangential: &[f64], out: &mut [f64]) -> Result<(), Failure> {
        let _ = (perpendicular, tangential, out);
        Err(Failure::failed("this boundary model applies no pair forces"))
    }

    /// Whether the model exports `wall_density` (and so overrides
    /// [`wall_density`](Self::wall_density)) and declares `ghost_state = 1` in its layout;
    /// `false` by default.
    const GHOST_STATE: bool = false;

    /// The density [kg/m³] of each boundary particle of a batch from what the host sampled at
    /// its ghost node: `out[i]` for sample `i` (`out.len() == ghosts.len()`). Called once per
    /// chunk per force evaluation, from several threads at once, only when
    /// [`GHOST_STATE`](Self::GHOST_STATE) is `true`.
    fn wall_density(&self, ghosts: &GhostView, out: &mut [f64]) -> Result<(), Failure> {
        let _ = (ghosts, out);
        Err(Failure::failed("this boundary model sets no wall density from ghost nodes"))
    }
}

/// `create` of an equation of state `T`.
///
/// # Safety
/// The pointers are those the host passed to `create`, valid as the ABI describes.
#[allow(clippy::too_many_arguments)]
pub unsafe fn eos_create<T: EquationOfState>(
    plugin: &str,
    allowed: &[&str],
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
) -> i32 {
    // SAFETY: the caller passes the host's pointers on, valid for this call.
    unsafe { create(plugin, allowed, settings, n_settings, env, handle_out, err, T::new) }
}

/// `create` of a boundary model `T`.
///
/// # Safety
/// The pointers are those the host passed to `create`, valid as the ABI describes.
#[allow(clippy::too_many_arguments)]
pub unsafe fn boundary_create<T: BoundaryModel>(
    plugin: &str,
    allowed: &[&str],
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
) -> i32 {
    // SAFETY: the caller passes the host's pointers on, valid for this call.
    unsafe { create(plugin, allowed, settings, n_settings, env, handle_out, err, T::new) }
}

/// `destroy` of a plugin whose state is `T`.
///
/// # Safety
/// `handle` is null or came from the `create` of the same plugin, and is not used again.
pub unsafe fn plugin_destroy<T>(handle: *mut c_void) {
    // SAFETY: the caller vouches for the handle, used for the last time.
    unsafe { destroy_handle::<T>(handle) }
}

/// `pressure` of an equation of state `T`.
///
/// # Safety
/// The pointers are those the host passed to `pressure`, valid as the ABI describes.
pub unsafe fn eos_pressure<T: EquationOfState>(
    handle: *const c_void,
    density: *const f64,
    pressure_out: *mut f64,
    n: usize,
    err: *mut ErrorBuf,
) -> i32 {
    let body = || {
        // SAFETY: the host's handle from `create`, its `n` densities and `n` pressures to write.
        let (eos, out, density) = unsafe { (handle_ref::<T>(handle)?, output(pressure_out, n)?, input(density, n)?) };
        eos.pressure_batch(density, out);
        Ok(())
    };
    // SAFETY: `err` is the host's buffer for this call.
    unsafe { guard(err, body) }
}

/// `layout` of a boundary model `T`.
///
/// # Safety
/// The pointers are those the host passed to `layout`, valid as the ABI describes.
pub unsafe fn boundary_layout<T: BoundaryModel>(
    handle: *const c_void,
    out: *mut BoundaryLayoutC,
    err: *mut ErrorBuf,
) -> i32 {
    let body = || {
        // SAFETY: the host's handle from `create`.
        let model = unsafe { handle_ref::<T>(handle) }?;
        if out.is_null() {
            return Err(Failure::failed("null layout pointer"));
        }
        let layout = BoundaryLayoutC { size: std::mem::size_of::<BoundaryLayoutC>() as u32, ..model.layout() };
        // SAFETY: the host's layout, at least its own `size` long (the first field of every
        // version), writable and unshared for the call.
        unsafe { write_whole_fields(&layout, out, std::ptr::addr_of!((*out).size).read() as usize) };
        Ok(())
    };
    // SAFETY: `err` is the host's buffer for this call.
    unsafe { guard(err, body) }
}

/// `wall_acceleration` of a boundary model `T`.
///
/// # Safety
/// The pointers are those the host passed to `wall_acceleration`, valid as the ABI describes.
pub unsafe fn boundary_wall_acceleration<T: BoundaryModel>(
    handle: *const c_void,
    batch: *const PairBatch,
    accel_out: *mut f64,
    err: *mut ErrorBuf,
) -> i32 {
    let body = || {
        // SAFETY: the host's handle from `create`.
        let model = unsafe { handle_ref::<T>(handle) }?;
        if batch.is_null() {
            return Err(Failure::failed("null pair batch"));
        }
        let mut pairs = PairBatch::EMPTY;
        // SAFETY: the host's batch, at least its own `size` long (its first field).
        unsafe { read_whole_fields(batch, std::ptr::addr_of!((*batch).size).read() as usize, &mut pairs) };
        let batch = pairs;
        // SAFETY: the batch's `n` distances of each kind and the host's `n` accelerations to write.
        let (perpendicular, tangential, out) = unsafe {
            (input(batch.perpendicular, batch.n)?, input(batch.tangential, batch.n)?, output(accel_out, batch.n)?)
        };
        model.wall_acceleration(perpendicular, tangential, out)
    };
    // SAFETY: `err` is the host's buffer for this call.
    unsafe { guard(err, body) }
}

/// `wall_density` of a boundary model `T`.
///
/// # Safety
/// The pointers are those the host passed to `wall_density`, valid as the ABI describes.
pub unsafe fn boundary_wall_density<T: BoundaryModel>(
    handle: *const c_void,
    ghosts: *const GhostBatch,
    density_out: *mut f64,
    err: *mut ErrorBuf,
) -> i32 {
    let body = || {
        // SAFETY: the host's handle from `create`.
        let model = unsafe { handle_ref::<T>(handle) }?;
        // SAFETY: the host's batch and its arrays, valid for this call.
        let ghosts = unsafe { GhostView::from_raw(ghosts) }?;
        // SAFETY: the host's `n` densities to write.
        let out = unsafe { output(density_out, ghosts.len()) }?;
        model.wall_density(&ghosts, out)
    };
    // SAFETY: `err` is the host's buffer for this call.
    unsafe { guard(err, body) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PluginDescriptor, ROLE_BOUNDARY, ROLE_EOS, STATUS_BAD_SETTINGS, STATUS_FAILED, STATUS_OK};

    struct Doubling {
        offset: f64,
    }

    impl EquationOfState for Doubling {
        fn new(settings: &Settings, _env: &Environment) -> Result<Self, Failure> {
            Ok(Doubling { offset: settings.number("offset", 0.0)? })
        }

        fn pressure(&self, density: f64) -> f64 {
            2.0 * density + self.offset
        }
    }

    struct Wall;

    impl BoundaryModel for Wall {
        fn new(_settings: &Settings, _env: &Environment) -> Result<Self, Failure> {
            Ok(Wall)
        }

        fn layout(&self) -> BoundaryLayoutC {
            BoundaryLayoutC { layers: 3, first_layer_depth: 0.5, joins_sums: 1, ..BoundaryLayoutC::EMPTY }
        }
    }

    /// A wall-state model: the Shepard density plus the kernel sum, to see both arrays arrive.
    struct Ghostly;

    impl BoundaryModel for Ghostly {
        const GHOST_STATE: bool = true;

        fn new(_settings: &Settings, _env: &Environment) -> Result<Self, Failure> {
            Ok(Ghostly)
        }

        fn layout(&self) -> BoundaryLayoutC {
            BoundaryLayoutC {
                layers: 3,
                first_layer_depth: 0.5,
                joins_sums: 1,
                ghost_state: 1,
                ..BoundaryLayoutC::EMPTY
            }
        }

        fn wall_density(&self, ghosts: &GhostView, out: &mut [f64]) -> Result<(), Failure> {
            for (i, rho) in out.iter_mut().enumerate() {
                *rho = ghosts.shepard_density[i] + ghosts.kernel_sum[i];
            }
            Ok(())
        }
    }

    mod eos {
        crate::eos_plugin!(super::Doubling, name = "doubling", keys = ["offset"], description = "P = 2 rho");
    }

    mod wall {
        // Only one set of entry symbols per crate: the descriptor alone.
        crate::boundary_plugin!(@descriptor super::Wall, "wall", [], "layers only");
    }

    mod ghostly {
        crate::boundary_plugin!(@descriptor super::Ghostly, "ghostly", [], "wall state");
    }

    fn make(descriptor: &PluginDescriptor, settings: &[Setting]) -> (i32, *mut c_void, ErrorBuf) {
        let mut handle = std::ptr::null_mut();
        let mut err = ErrorBuf::new();
        let create = descriptor.create.unwrap();
        let status = unsafe { create(settings.as_ptr(), settings.len(), &Environment::EMPTY, &mut handle, &mut err) };
        (status, handle, err)
    }

    #[test]
    fn an_eos_macro_exports_its_batch_function() {
        let d = &eos::DESCRIPTOR;
        assert_eq!((d.role, unsafe { d.name.as_str() }), (ROLE_EOS, Some("doubling")));
        assert!(d.layout.is_none() && d.wall_acceleration.is_none());
        let offset = Setting { key: crate::StrRef::new("offset"), number: 1.0, ..Setting::EMPTY };
        let (status, handle, _) = make(d, &[offset]);
        assert_eq!(status, STATUS_OK);
        let (density, mut out, mut err) = ([1.0, 2.0], [0.0; 2], ErrorBuf::new());
        let status = unsafe { d.pressure.unwrap()(handle, density.as_ptr(), out.as_mut_ptr(), 2, &mut err) };
        assert_eq!((status, out), (STATUS_OK, [3.0, 5.0]));
        let status = unsafe { d.pressure.unwrap()(handle, std::ptr::null(), out.as_mut_ptr(), 2, &mut err) };
        assert_eq!((status, err.message()), (STATUS_FAILED, "null input array for 2 values".to_string()));
        unsafe { d.destroy.unwrap()(handle) };

        let bad = Setting { key: crate::StrRef::new("ofset"), ..offset };
        let (status, _, err) = make(d, &[bad]);
        assert_eq!(status, STATUS_BAD_SETTINGS);
        assert_eq!(err.message(), "unknown setting `ofset` (plugin `doubling`; allowed keys: offset)");
    }

    #[test]
    fn a_boundary_macro_leaves_out_pair_forces_unless_asked() {
        let d = &wall::DESCRIPTOR;
        assert_eq!(d.role, ROLE_BOUNDARY);
        assert!(d.pressure.is_none() && d.wall_acceleration.is_none() && d.wall_density.is_none());
        let (status, handle, _) = make(d, &[]);
        assert_eq!(status, STATUS_OK);
        let mut layout = BoundaryLayoutC::EMPTY;
        let mut err = ErrorBuf::new();
        assert_eq!(unsafe { d.layout.unwrap()(handle, &mut layout, &mut err) }, STATUS_OK);
        assert_eq!((layout.layers, layout.joins_sums, layout.ghost_state), (3, 1, 0));
        unsafe { d.destroy.unwrap()(handle) };
    }

    #[test]
    fn a_layout_writes_only_the_fields_an_older_host_has_room_for() {
        let d = &ghostly::DESCRIPTOR;
        let (_, handle, _) = make(d, &[]);
        // A host built before `ghost_state` was appended: its struct ends at `force_range`.
        let room = std::mem::offset_of!(BoundaryLayoutC, ghost_state);
        let mut host = BoundaryLayoutC { size: room as u32, ghost_state: 7, ..BoundaryLayoutC::EMPTY };
        let mut err = ErrorBuf::new();
        assert_eq!(unsafe { d.layout.unwrap()(handle, &mut host, &mut err) }, STATUS_OK);
        assert_eq!((host.layers, host.first_layer_depth), (3, 0.5));
        assert_eq!(host.ghost_state, 7, "a field beyond the host's size is not written");
        assert_eq!(host.size as usize, std::mem::size_of::<BoundaryLayoutC>(), "the plugin's size comes back");
        unsafe { d.destroy.unwrap()(handle) };
    }

    #[test]
    fn a_ghost_state_macro_exports_wall_density_over_the_batch() {
        let d = &ghostly::DESCRIPTOR;
        assert!(d.wall_density.is_some() && d.wall_acceleration.is_none());
        let (_, handle, _) = make(d, &[]);
        let (shepard, kernel_sum, zeros) = ([1000.0, 1001.0], [0.5, 0.25], [0.0; 6]);
        let batch = GhostBatch {
            n: 2,
            shepard_density: shepard.as_ptr(),
            corrected_density: shepard.as_ptr(),
            density_gradient: zeros.as_ptr(),
            kernel_sum: kernel_sum.as_ptr(),
            determinant: shepard.as_ptr(),
            wall_offset: zeros.as_ptr(),
            ghost_position: zeros.as_ptr(),
            normal: zeros.as_ptr(),
            wall_velocity: zeros.as_ptr(),
            ..GhostBatch::EMPTY
        };
        let (mut out, mut err) = ([0.0; 2], ErrorBuf::new());
        let wall_density = d.wall_density.unwrap();
        assert_eq!(unsafe { wall_density(handle, &batch, out.as_mut_ptr(), &mut err) }, STATUS_OK);
        assert_eq!(out, [1000.5, 1001.25]);
        let status = unsafe { wall_density(handle, &batch, std::ptr::null_mut(), &mut err) };
        assert_eq!((status, err.message()), (STATUS_FAILED, "null output array for 2 values".to_string()));
        unsafe { d.destroy.unwrap()(handle) };
    }
}
