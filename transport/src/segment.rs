//! A small shared-memory segment of iceoryx2's storage layer, owned by the process that
//! makes it: the robots' bells ([`crate::bell`]) and the shards' doors ([`crate::door`]).

use std::fmt::Debug;

use iceoryx2::prelude::{FileName, ZeroCopySend};
use iceoryx2_cal::dynamic_storage::DynamicStorageBuilder;
use iceoryx2_cal::dynamic_storage::posix_shared_memory::{Builder, Configuration, Storage};
use iceoryx2_cal::named_concept::{NamedConceptBuilder, NamedConceptMgmt};

use crate::{Result, err};

/// Makes segment `name` under `config` holding `T::default()`, removed when dropped; one
/// a crashed process of the same role left under the name is replaced. `what` names it in
/// an error.
pub(crate) fn create_replacing<T>(
    name: &FileName,
    config: &Configuration<T>,
    what: &str,
) -> Result<Storage<T>>
where
    T: Send + Sync + Debug + ZeroCopySend + Default,
{
    let build = || {
        Builder::<T>::new(name)
            .config(config)
            .has_ownership(true)
            .initializer(|state, _| {
                state.write(T::default());
                true
            })
            .create()
    };
    match build() {
        Ok(s) => Ok(s),
        Err(_) => {
            // SAFETY: the caller's name is one only its role makes in this run.
            let _ = unsafe { <Storage<T> as NamedConceptMgmt>::remove_cfg(name, config) };
            build().map_err(|e| err(what, e))
        }
    }
}
