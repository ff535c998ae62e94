//! Reading the scenario's settings inside a plugin, with messages that name the plugin and list
//! the keys it accepts; and the `create` helper that ties settings, environment and handle.

use std::ffi::c_void;
use std::ops::RangeInclusive;

use crate::abi::{Environment, Setting};
use crate::append_only::read_whole_fields;
use crate::codes::{SETTING_NUMBER, SETTING_WORD};
use crate::export::into_handle;
use crate::guard::{guard, ErrorBuf, Failure};

/// The value of one setting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SettingValue<'a> {
    Number(f64),
    Word(&'a str),
}

/// A plugin's settings, checked against the keys it accepts.
#[derive(Debug, Clone)]
pub struct Settings<'a> {
    plugin: &'a str,
    allowed: &'a [&'a str],
    entries: Vec<(&'a str, SettingValue<'a>)>,
}

impl<'a> Settings<'a> {
    /// Settings from plain `(key, value)` pairs; an unknown or repeated key is a failure.
    pub fn new(
        plugin: &'a str,
        allowed: &'a [&'a str],
        entries: Vec<(&'a str, SettingValue<'a>)>,
    ) -> Result<Self, Failure> {
        let settings = Settings { plugin, allowed, entries };
        for (i, (key, _)) in settings.entries.iter().enumerate() {
            if !allowed.contains(key) {
                return Err(settings.error(format!("unknown setting `{key}`")));
            }
            if settings.entries[..i].iter().any(|(k, _)| k == key) {
                return Err(settings.error(format!("setting `{key}` is given twice")));
            }
        }
        Ok(settings)
    }

    /// Reads the host's C array of settings: `n` elements lying `size` bytes apart (the `size` of
    /// the first), each read with whole fields only.
    ///
    /// # Safety
    /// `ptr` is null with `n == 0`, or points to `n` [`Setting`]s of the host's `size` whose
    /// strings outlive `'a`.
    pub unsafe fn from_raw(
        plugin: &'a str,
        allowed: &'a [&'a str],
        ptr: *const Setting,
        n: usize,
    ) -> Result<Self, Failure> {
        if n > 0 && ptr.is_null() {
            return Err(Failure::failed("null settings array"));
        }
        // SAFETY: non-null when `n > 0`; `size` is the first field of every version.
        let stride = if n == 0 { 0 } else { unsafe { std::ptr::addr_of!((*ptr).size).read() as usize } };
        if n > 0 && stride < std::mem::size_of::<u32>() {
            return Err(Failure::failed(format!("settings of {stride} bytes")));
        }
        let mut entries = Vec::with_capacity(n);
        for i in 0..n {
            let mut s = Setting::EMPTY;
            // SAFETY: element `i` of the host's array starts `i * stride` bytes in and is `stride`
            // bytes long; the read needs no alignment.
            unsafe { read_whole_fields(ptr.cast::<u8>().add(i * stride).cast::<Setting>(), stride, &mut s) };
            // SAFETY: the caller vouches that the strings live for `'a`.
            let key = unsafe { s.key.as_str() }.ok_or_else(|| Failure::bad_settings("a setting key is not UTF-8"))?;
            let value = match s.kind {
                SETTING_NUMBER => SettingValue::Number(s.number),
                // SAFETY: as above.
                SETTING_WORD => SettingValue::Word(
                    unsafe { s.word.as_str() }
                        .ok_or_else(|| Failure::bad_settings(format!("setting `{key}` is not UTF-8")))?,
                ),
                other => return Err(Failure::bad_settings(format!("setting `{key}` has unknown kind {other}"))),
            };
            entries.push((key, value));
        }
        Settings::new(plugin, allowed, entries)
    }

    /// A bad-settings failure whose message names the plugin and lists the accepted keys.
    pub fn error(&self, what: impl std::fmt::Display) -> Failure {
        let keys = if self.allowed.is_empty() {
            "it takes no settings".to_string()
        } else {
            format!("allowed keys: {}", self.allowed.join(", "))
        };
        Failure::bad_settings(format!("{what} (plugin `{}`; {keys})", self.plugin))
    }

    /// The value of `key`, if given.
    pub fn get(&self, key: &str) -> Option<SettingValue<'a>> {
        self.entries.iter().find(|(k, _)| *k == key).map(|(_, v)| *v)
    }

    /// The finite number `key`, or `default` when not given.
    pub fn number(&self, key: &str, default: f64) -> Result<f64, Failure> {
        match self.get(key) {
            None => Ok(default),
            Some(SettingValue::Number(v)) if v.is_finite() => Ok(v),
            Some(SettingValue::Number(v)) => Err(self.error(format!("`{key}` must be a finite number, got {v}"))),
            Some(SettingValue::Word(w)) => Err(self.error(format!("`{key}` must be a number, got the word `{w}`"))),
        }
    }

    /// The whole number `key` within `range`, or `default` when not given.
    pub fn whole_number(&self, key: &str, default: u32, range: RangeInclusive<u32>) -> Result<u32, Failure> {
        let v = self.number(key, f64::from(default))?;
        if v.fract() != 0.0 || v < f64::from(*range.start()) || v > f64::from(*range.end()) {
            return Err(self.error(format!(
                "`{key}` must be a whole number from {} to {}, got {v}",
                range.start(),
                range.end()
            )));
        }
        Ok(v as u32)
    }
}

/// The whole body of a plugin's exported `create`: reads the settings (failing on keys not in
/// `allowed`) and the environment, runs `build` under the panic [`guard`] and writes the handle.
///
/// # Safety
/// The pointers are those the host passed to `create`, valid as the ABI describes.
// Mirrors the C `create` signature plus the plugin name, allowed keys and the builder.
#[allow(clippy::too_many_arguments)]
pub unsafe fn create<T: Send + Sync + 'static>(
    plugin: &str,
    allowed: &[&str],
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
    build: impl FnOnce(&Settings, &Environment) -> Result<T, Failure>,
) -> i32 {
    let body = || {
        if env.is_null() || handle_out.is_null() {
            return Err(Failure::failed("null environment or handle pointer"));
        }
        // SAFETY: the host passes its settings array, valid for this call.
        let settings = unsafe { Settings::from_raw(plugin, allowed, settings, n_settings) }?;
        let mut environment = Environment::EMPTY;
        // SAFETY: non-null; the host's struct is at least as long as its own `size` says.
        unsafe { read_whole_fields(env, std::ptr::addr_of!((*env).size).read() as usize, &mut environment) };
        let state = build(&settings, &environment)?;
        // SAFETY: non-null, writable by the ABI.
        unsafe { *handle_out = into_handle(state) };
        Ok(())
    };
    // SAFETY: `err` is the host's buffer for this call.
    unsafe { guard(err, body) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_keys_list_the_allowed_ones() {
        let e = Settings::new("tait", &["gamma"], vec![("gama", SettingValue::Number(7.0))]).unwrap_err();
        assert_eq!(e.status, crate::STATUS_BAD_SETTINGS);
        assert_eq!(e.message, "unknown setting `gama` (plugin `tait`; allowed keys: gamma)");
    }

    #[test]
    fn whole_numbers_reject_fractions_and_out_of_range() {
        let s = Settings::new("dynamic", &["layers"], vec![("layers", SettingValue::Number(2.5))]).unwrap();
        assert!(s.whole_number("layers", 2, 1..=8).unwrap_err().message.contains("got 2.5"));
        let s = Settings::new("dynamic", &["layers"], vec![("layers", SettingValue::Number(3.0))]).unwrap();
        assert_eq!(s.whole_number("layers", 2, 1..=8).unwrap(), 3);
        let s = Settings::new("dynamic", &["layers"], vec![]).unwrap();
        assert_eq!(s.whole_number("layers", 2, 1..=8).unwrap(), 2);
    }

    #[test]
    fn a_settings_array_is_walked_by_the_hosts_size() {
        // A host whose settings are 8 bytes longer than ours: each element is read at its own
        // offset, and the tail we do not know is skipped.
        #[repr(C)]
        #[derive(Clone, Copy)]
        struct Longer {
            setting: Setting,
            later: f64,
        }
        let size = std::mem::size_of::<Longer>() as u32;
        let first = Setting { size, key: crate::StrRef::new("s"), number: 8.0, ..Setting::EMPTY };
        let second = Setting { size, key: crate::StrRef::new("b"), number: 1.5, ..Setting::EMPTY };
        let host = [Longer { setting: first, later: -1.0 }, Longer { setting: second, later: -1.0 }];
        let s = unsafe { Settings::from_raw("repulsive", &["s", "b"], host.as_ptr().cast(), 2) }.unwrap();
        assert_eq!((s.number("s", 0.0).unwrap(), s.number("b", 0.0).unwrap()), (8.0, 1.5));
    }
}
