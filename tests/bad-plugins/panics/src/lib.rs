//! A well-formed EOS whose `pressure` panics: the guard must turn that into a status.

use std::ffi::c_void;

use sphwave_plugin_api::{
    create, destroy_handle, guard, input, output, Environment, ErrorBuf, Failure, PluginDescriptor, Setting, Settings,
    StrRef, ROLE_EOS,
};

struct Nothing;

fn build(_: &Settings, _: &Environment) -> Result<Nothing, Failure> {
    Ok(Nothing)
}

unsafe extern "C" fn bad_create(
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe { create("panics", &[], settings, n_settings, env, handle_out, err, build) }
}

unsafe extern "C" fn bad_destroy(handle: *mut c_void) {
    unsafe { destroy_handle::<Nothing>(handle) }
}

unsafe extern "C" fn bad_pressure(
    _handle: *const c_void,
    density: *const f64,
    pressure_out: *mut f64,
    n: usize,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe {
        guard(err, || {
            let density = input(density, n)?;
            for (i, p) in output(pressure_out, n)?.iter_mut().enumerate() {
                if density[i] > 0.0 {
                    panic!("deliberate panic at index {i}");
                }
                *p = 0.0;
            }
            Ok(())
        })
    }
}

static DESCRIPTOR: PluginDescriptor = PluginDescriptor {
    role: ROLE_EOS,
    name: StrRef::new("panics"),
    create: Some(bad_create),
    destroy: Some(bad_destroy),
    pressure: Some(bad_pressure),
    ..PluginDescriptor::EMPTY
};

sphwave_plugin_api::export_plugin!(DESCRIPTOR);
