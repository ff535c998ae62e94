//! The thread pool the particle loops run on, sized from `--threads`.

/// Size rayon's global pool for the particle loops; `None` keeps one thread per core.
pub fn set_threads(threads: Option<usize>) {
    if let Some(n) = threads {
        if rayon::ThreadPoolBuilder::new().num_threads(n.max(1)).build_global().is_err() {
            eprintln!("warning: the thread pool was already set up; --threads ignored");
        }
    }
}
