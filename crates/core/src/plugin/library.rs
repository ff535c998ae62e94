//! Opening a plugin library: load it once and keep it for the life of the process, check the ABI
//! version before anything else (the current one or version 1), then read and validate its
//! descriptor with whole fields only.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use libloading::Library;
use sphwave_plugin_api::{read_whole_fields, PluginDescriptor, ABI_VERSION, DESCRIPTOR_SYMBOL, VERSION_SYMBOL};

use super::descriptor::{Descriptor, Function};
use super::error::{PluginError, PluginErrorKind};
use super::search::{PluginSearch, Role};
use super::v1;

/// The smallest descriptor of the current version: its every field (nothing has been appended
/// to version 2 yet).
const MIN_DESCRIPTOR_SIZE: usize = std::mem::size_of::<PluginDescriptor>();

/// Every library loaded so far, by path. Never emptied: a library is never unloaded, so function
/// pointers and static data taken from it stay valid for the life of the process.
static LOADED: Mutex<Vec<(PathBuf, &'static Library)>> = Mutex::new(Vec::new());

/// A checked plugin library: its name, where it was found, and its descriptor (copied in the
/// version it was built with, fields it was built without left absent).
#[derive(Debug, Clone)]
pub(crate) struct PluginLibrary {
    pub name: String,
    pub path: PathBuf,
    pub descriptor: Descriptor,
}

impl PluginLibrary {
    /// The setting keys the plugin declares, or `None` when it does not say.
    pub fn setting_keys(&self) -> Option<Vec<String>> {
        let (ptr, count) = self.descriptor.setting_keys();
        if ptr.is_null() {
            return None;
        }
        // SAFETY: the descriptor's key array is static data of the never-unloaded library, of
        // `setting_key_count` strings by the ABI.
        let keys = unsafe { std::slice::from_raw_parts(ptr, count) };
        // SAFETY: as above, each string is static.
        Some(keys.iter().map(|k| unsafe { k.as_str() }.unwrap_or("(not UTF-8)").to_string()).collect())
    }
}

type VersionFn = unsafe extern "C" fn() -> u32;
// Every version's descriptor starts with the same 8-byte header (`abi_version`, `size`); the
// pointer is read as the current struct only after its version is known.
type DescriptorFn = unsafe extern "C" fn() -> *const PluginDescriptor;

/// Finds, loads and checks the `role` plugin called `name`.
pub(crate) fn open(search: &PluginSearch, role: Role, name: &str) -> Result<PluginLibrary, PluginError> {
    let path = search.locate(role, name)?;
    let fail = |kind, message: String| PluginError::new(name, kind, format!("{}: {message}", path.display()));
    let library = load(&path).map_err(|e| fail(PluginErrorKind::Failed, format!("cannot load the library: {e}")))?;

    // The version comes first: nothing else is read from a library built for another ABI.
    let version_fn: VersionFn = symbol(library, VERSION_SYMBOL).map_err(|e| fail(PluginErrorKind::MissingSymbol, e))?;
    // SAFETY: the symbol has the ABI's signature by the ABI's first rule; a library that lies here
    // is beyond any check.
    let version = unsafe { version_fn() };
    let min_size = match version {
        ABI_VERSION => MIN_DESCRIPTOR_SIZE,
        sphwave_plugin_api::v1::ABI_VERSION => v1::MIN_DESCRIPTOR_SIZE,
        _ => {
            return Err(fail(
                PluginErrorKind::AbiMismatch,
                format!(
                    "built for plugin ABI version {version}, but this sphwave uses version {ABI_VERSION} (and still \
                     loads version 1); rebuild the plugin against sphwave-plugin-api with ABI_VERSION = {ABI_VERSION}"
                ),
            ))
        }
    };

    let descriptor_fn: DescriptorFn =
        symbol(library, DESCRIPTOR_SYMBOL).map_err(|e| fail(PluginErrorKind::MissingSymbol, e))?;
    // SAFETY: as for the version symbol; the signature is the same in every version.
    let raw = unsafe { descriptor_fn() };
    if raw.is_null() {
        return Err(fail(PluginErrorKind::Failed, "the descriptor pointer is null".into()));
    }
    // SAFETY: a non-null descriptor starts with `abi_version` and `size` in every version.
    let (descriptor_version, size) =
        unsafe { (std::ptr::addr_of!((*raw).abi_version).read(), std::ptr::addr_of!((*raw).size).read() as usize) };
    if descriptor_version != version {
        return Err(fail(
            PluginErrorKind::AbiMismatch,
            format!("descriptor of ABI version {descriptor_version}, but the library reports version {version}"),
        ));
    }
    if size < min_size {
        return Err(fail(
            PluginErrorKind::Failed,
            format!("descriptor of {size} bytes; ABI version {version} needs at least {min_size}"),
        ));
    }
    let descriptor = if version == ABI_VERSION {
        let mut current = PluginDescriptor::EMPTY;
        // SAFETY: the plugin's static descriptor is `size` bytes long; every field is plain data.
        unsafe { read_whole_fields(raw, size, &mut current) };
        Descriptor::Current(current)
    } else {
        // SAFETY: as above, in version 1's layout.
        Descriptor::Version1(unsafe { v1::read(raw.cast(), size) })
    };

    if descriptor.role() != role.code() {
        return Err(fail(
            PluginErrorKind::Failed,
            format!("the descriptor's role code {} is not a {role}", descriptor.role()),
        ));
    }
    // SAFETY: the descriptor's strings are static data of the never-unloaded library.
    let declared = unsafe { descriptor.name().as_str() }.unwrap_or("(not UTF-8)");
    if declared != name {
        return Err(fail(
            PluginErrorKind::Failed,
            format!("the file is named for `{name}` but the plugin calls itself `{declared}`"),
        ));
    }
    for (function, word) in [(Function::Create, "create"), (Function::Destroy, "destroy")] {
        if !descriptor.has(function) {
            return Err(fail(PluginErrorKind::MissingSymbol, format!("the descriptor has no `{word}` function")));
        }
    }
    Ok(PluginLibrary { name: name.to_string(), path, descriptor })
}

/// The library at `path`, loaded now or earlier; never unloaded.
fn load(path: &Path) -> Result<&'static Library, libloading::Error> {
    let key = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
    let mut loaded = LOADED.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some((_, library)) = loaded.iter().find(|(p, _)| *p == key) {
        return Ok(library);
    }
    // SAFETY: loading runs the library's initialisers; plugins are trusted code that the user put
    // on the search path, named by role and a checked name.
    let library: &'static Library = Box::leak(Box::new(unsafe { Library::new(&key) }?));
    loaded.push((key, library));
    Ok(library)
}

/// The function `symbol` (NUL-terminated) of `library`, copied out as a plain function pointer.
fn symbol<T: Copy>(library: &'static Library, symbol: &[u8]) -> Result<T, String> {
    // SAFETY: `T` is the function type the ABI gives this symbol; the library is never unloaded,
    // so the pointer outlives the `Symbol`.
    unsafe { library.get::<T>(symbol) }.map(|s| *s).map_err(|e| {
        let name = String::from_utf8_lossy(symbol.strip_suffix(b"\0").unwrap_or(symbol)).into_owned();
        format!("does not export `{name}` ({e})")
    })
}
