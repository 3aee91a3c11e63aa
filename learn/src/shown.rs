//! Paths as the learner reads them: from the current folder when they are inside it.

use std::path::Path;

/// `path`, relative to the current folder if it is inside it (`.` for the folder itself).
pub fn shown(path: &Path) -> String {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    if let Ok(here) = std::env::current_dir()
        && let Ok(rest) = absolute.strip_prefix(&here)
    {
        if rest.as_os_str().is_empty() {
            return ".".to_string();
        }
        return rest.display().to_string();
    }
    path.display().to_string()
}
