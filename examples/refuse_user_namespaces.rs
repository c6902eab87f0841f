//! `refuse_user_namespaces PROGRAM ARGS...`: runs PROGRAM as on a kernel that refuses new
//! user namespaces (for `tests/sandbox.rs`): a seccomp filter answers `clone3` with ENOSYS
//! (callers fall back to `clone`, as on old kernels) and `clone` or `unshare` with
//! `CLONE_NEWUSER` with EPERM, as the kernel does when unprivileged user namespaces are off.

use std::collections::BTreeMap;
use std::os::unix::process::CommandExt;

use seccompiler::{
    SeccompAction, SeccompCmpArgLen, SeccompCmpOp, SeccompCondition, SeccompFilter, SeccompRule,
    TargetArch,
};

fn filter(rules: Vec<(i64, Vec<SeccompRule>)>, errno: i32) -> seccompiler::BpfProgram {
    let arch = TargetArch::try_from(std::env::consts::ARCH).expect("a known architecture");
    SeccompFilter::new(
        rules.into_iter().collect::<BTreeMap<_, _>>(),
        SeccompAction::Allow,
        SeccompAction::Errno(errno as u32),
        arch,
    )
    .and_then(TryInto::try_into)
    .expect("a valid filter")
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    assert!(
        !args.is_empty(),
        "usage: refuse_user_namespaces PROGRAM ARGS..."
    );
    let new_user = || {
        let flag = libc::CLONE_NEWUSER as u64;
        vec![
            SeccompRule::new(vec![
                SeccompCondition::new(
                    0,
                    SeccompCmpArgLen::Qword,
                    SeccompCmpOp::MaskedEq(flag),
                    flag,
                )
                .expect("a condition"),
            ])
            .expect("a rule"),
        ]
    };
    let refuse = filter(
        vec![
            (libc::SYS_clone, new_user()),
            (libc::SYS_unshare, new_user()),
        ],
        libc::EPERM,
    );
    let unknown = filter(vec![(libc::SYS_clone3, Vec::new())], libc::ENOSYS);
    assert_eq!(
        // SAFETY: sets this process's own flag.
        unsafe { libc::prctl(libc::PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) },
        0
    );
    seccompiler::apply_filter(&refuse).expect("filter applied");
    seccompiler::apply_filter(&unknown).expect("filter applied");
    let e = std::process::Command::new(&args[0]).args(&args[1..]).exec();
    eprintln!("refuse_user_namespaces: {}: {e}", args[0]);
    std::process::exit(127);
}
