//! The two macros a plugin declares itself with: each writes the plugin's `extern "C"`
//! functions (one call of a generic helper of `plugin.rs` each, under the panic guard), its
//! `DESCRIPTOR` static and the two entry symbols.

/// Declares an equation-of-state plugin whose state is `$state` (an [`EquationOfState`](crate::EquationOfState)): writes
/// its `extern "C"` functions, `pub static DESCRIPTOR` and the two entry symbols.
///
/// ```ignore
/// sphwave_plugin_api::eos_plugin!(Tait, name = "tait", keys = ["gamma"], description = "Tait's equation");
/// ```
#[macro_export]
macro_rules! eos_plugin {
    ($state:ty, name = $name:expr, keys = [$($key:expr),* $(,)?], description = $description:expr $(,)?) => {
        $crate::eos_plugin!(@descriptor $state, $name, [$($key),*], $description);
        $crate::export_plugin!(DESCRIPTOR);
    };
    // The descriptor alone, without the entry symbols (which a crate can define only once).
    (@descriptor $state:ty, $name:expr, [$($key:expr),*], $description:expr) => {
        /// This plugin's descriptor (made by `sphwave_plugin_api::eos_plugin!`).
        pub static DESCRIPTOR: $crate::PluginDescriptor = {
            const NAME: &str = $name;
            const KEYS: &[&str] = &[$($key),*];
            const KEY_REFS: &[$crate::StrRef] = &[$($crate::StrRef::new($key)),*];

            unsafe extern "C" fn create(
                settings: *const $crate::Setting,
                n_settings: usize,
                env: *const $crate::Environment,
                handle_out: *mut *mut ::std::ffi::c_void,
                err: *mut $crate::ErrorBuf,
            ) -> i32 {
                // SAFETY: the host's pointers, passed on as the ABI describes.
                unsafe { $crate::eos_create::<$state>(NAME, KEYS, settings, n_settings, env, handle_out, err) }
            }

            unsafe extern "C" fn destroy(handle: *mut ::std::ffi::c_void) {
                // SAFETY: the host's handle from `create`, used for the last time.
                unsafe { $crate::plugin_destroy::<$state>(handle) }
            }

            unsafe extern "C" fn pressure(
                handle: *const ::std::ffi::c_void,
                density: *const f64,
                pressure_out: *mut f64,
                n: usize,
                err: *mut $crate::ErrorBuf,
            ) -> i32 {
                // SAFETY: the host's pointers, passed on as the ABI describes.
                unsafe { $crate::eos_pressure::<$state>(handle, density, pressure_out, n, err) }
            }

            $crate::PluginDescriptor {
                role: $crate::ROLE_EOS,
                name: $crate::StrRef::new(NAME),
                description: $crate::StrRef::new($description),
                create: Some(create),
                destroy: Some(destroy),
                pressure: Some(pressure),
                setting_keys: KEY_REFS.as_ptr(),
                setting_key_count: KEY_REFS.len(),
                ..$crate::PluginDescriptor::EMPTY
            }
        };
    };
}

/// Declares a boundary-model plugin whose state is `$state` (a [`BoundaryModel`](crate::BoundaryModel)): writes its
/// `extern "C"` functions, `pub static DESCRIPTOR` and the two entry symbols. `wall_acceleration`
/// is exported only when `$state::PAIR_FORCES` is `true`, `wall_density` only when
/// `$state::GHOST_STATE` is.
///
/// ```ignore
/// sphwave_plugin_api::boundary_plugin!(Dynamic, name = "dynamic", keys = ["layers"], description = "…");
/// ```
#[macro_export]
macro_rules! boundary_plugin {
    ($state:ty, name = $name:expr, keys = [$($key:expr),* $(,)?], description = $description:expr $(,)?) => {
        $crate::boundary_plugin!(@descriptor $state, $name, [$($key),*], $description);
        $crate::export_plugin!(DESCRIPTOR);
    };
    // The descriptor alone, without the entry symbols (which a crate can define only once).
    (@descriptor $state:ty, $name:expr, [$($key:expr),*], $description:expr) => {
        /// This plugin's descriptor (made by `sphwave_plugin_api::boundary_plugin!`).
        pub static DESCRIPTOR: $crate::PluginDescriptor = {
            const NAME: &str = $name;
            const KEYS: &[&str] = &[$($key),*];
            const KEY_REFS: &[$crate::StrRef] = &[$($crate::StrRef::new($key)),*];

            unsafe extern "C" fn create(
                settings: *const $crate::Setting,
                n_settings: usize,
                env: *const $crate::Environment,
                handle_out: *mut *mut ::std::ffi::c_void,
                err: *mut $crate::ErrorBuf,
            ) -> i32 {
                // SAFETY: the host's pointers, passed on as the ABI describes.
                unsafe { $crate::boundary_create::<$state>(NAME, KEYS, settings, n_settings, env, handle_out, err) }
            }

            unsafe extern "C" fn destroy(handle: *mut ::std::ffi::c_void) {
                // SAFETY: the host's handle from `create`, used for the last time.
                unsafe { $crate::plugin_destroy::<$state>(handle) }
            }

            unsafe extern "C" fn layout(
                handle: *const ::std::ffi::c_void,
                out: *mut $crate::BoundaryLayoutC,
                err: *mut $crate::ErrorBuf,
            ) -> i32 {
                // SAFETY: the host's pointers, passed on as the ABI describes.
                unsafe { $crate::boundary_layout::<$state>(handle, out, err) }
            }

            unsafe extern "C" fn wall_acceleration(
                handle: *const ::std::ffi::c_void,
                batch: *const $crate::PairBatch,
                accel_out: *mut f64,
                err: *mut $crate::ErrorBuf,
            ) -> i32 {
                // SAFETY: the host's pointers, passed on as the ABI describes.
                unsafe { $crate::boundary_wall_acceleration::<$state>(handle, batch, accel_out, err) }
            }

            unsafe extern "C" fn wall_density(
                handle: *const ::std::ffi::c_void,
                ghosts: *const $crate::GhostBatch,
                density_out: *mut f64,
                err: *mut $crate::ErrorBuf,
            ) -> i32 {
                // SAFETY: the host's pointers, passed on as the ABI describes.
                unsafe { $crate::boundary_wall_density::<$state>(handle, ghosts, density_out, err) }
            }

            $crate::PluginDescriptor {
                role: $crate::ROLE_BOUNDARY,
                name: $crate::StrRef::new(NAME),
                description: $crate::StrRef::new($description),
                create: Some(create),
                destroy: Some(destroy),
                layout: Some(layout),
                wall_acceleration: if <$state as $crate::BoundaryModel>::PAIR_FORCES {
                    Some(wall_acceleration)
                } else {
                    None
                },
                wall_density: if <$state as $crate::BoundaryModel>::GHOST_STATE { Some(wall_density) } else { None },
                setting_keys: KEY_REFS.as_ptr(),
                setting_key_count: KEY_REFS.len(),
                ..$crate::PluginDescriptor::EMPTY
            }
        };
    };
}
