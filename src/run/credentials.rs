//! The credentials a run hands its robots' hosts: one zenoh user and password per share,
//! made when the run starts, written where only the run's user can read them, and removed
//! when the run ends (they open nothing once it is over).
//!
//! `<out>/credentials/` (mode 0700) holds `dictionary`, every share's `user:password`
//! line for the run's gateway, and `host-<k>`, share `k`'s own line for its `swarm host
//! --credential` (each mode 0600).

use std::io::Write;
use std::os::unix::fs::{DirBuilderExt, OpenOptionsExt};
use std::path::{Path, PathBuf};

use swarm_wire::spec::{Credential, credential_user};

/// The directory of a run's credentials.
pub fn dir(out: &Path) -> PathBuf {
    out.join("credentials")
}

/// The run's gateway's dictionary of every share's credential.
pub fn dictionary(out: &Path) -> PathBuf {
    dir(out).join("dictionary")
}

/// Share `share`'s credential file, for its `swarm host --credential`.
pub fn share_file(out: &Path, share: usize) -> PathBuf {
    dir(out).join(credential_user(share))
}

/// Makes a credential for each of `shares` shares and writes them (see the module's
/// documentation); returns each share's file.
pub fn write(out: &Path, shares: usize) -> std::io::Result<Vec<PathBuf>> {
    // A run that was killed may have left its own; they open nothing now.
    remove(out);
    let written = write_new(out, shares);
    if written.is_err() {
        remove(out);
    }
    written
}

fn write_new(out: &Path, shares: usize) -> std::io::Result<Vec<PathBuf>> {
    std::fs::DirBuilder::new().mode(0o700).create(dir(out))?;
    let credentials: Vec<Credential> = (0..shares)
        .map(|share| Credential {
            user: credential_user(share),
            password: swarm_view::server::new_token(),
        })
        .collect();
    let private = |path: &Path, text: &str| {
        std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .mode(0o600)
            .open(path)
            .and_then(|mut f| f.write_all(text.as_bytes()))
    };
    let all: String = credentials.iter().map(Credential::line).collect();
    private(&dictionary(out), &all)?;
    let mut files = Vec::new();
    for (share, credential) in credentials.iter().enumerate() {
        let file = share_file(out, share);
        private(&file, &credential.line())?;
        files.push(file);
    }
    Ok(files)
}

/// Removes the run's credentials, if it has any.
pub fn remove(out: &Path) {
    let _ = std::fs::remove_dir_all(dir(out));
}

#[cfg(test)]
mod tests {
    use std::os::unix::fs::PermissionsExt;

    use super::*;

    #[test]
    fn each_share_gets_its_own_private_credential_and_the_dictionary_lists_them_all() {
        let out = tempfile::tempdir().unwrap();
        let files = write(out.path(), 2).unwrap();
        let [a, b] = [0, 1].map(|k| Credential::read(&files[k]).unwrap());
        assert_eq!((a.user.as_str(), b.user.as_str()), ("host-0", "host-1"));
        assert_ne!(a.password, b.password);
        assert_eq!(a.password.len(), 32, "128 random bits in hex");
        let dict = std::fs::read_to_string(dictionary(out.path())).unwrap();
        assert_eq!(dict, a.line() + &b.line());
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&dir(out.path())), 0o700);
        for f in files.iter().chain([&dictionary(out.path())]) {
            assert_eq!(mode(f), 0o600, "{}", f.display());
        }
        remove(out.path());
        assert!(!dir(out.path()).exists());
    }
}
