//! The iceoryx2 service variant a swarm run uses: iceoryx2's own `ipc::Service` in every
//! respect except its events, whose wake-up is a Linux futex in the event's shared memory
//! instead of a Unix datagram socket.
//!
//! Why: one robot tick in lockstep is one wake-up each way. With the socket trigger a
//! listener's timed wait costs seven system calls (`setsockopt` for the timeout, a blocking
//! `recvfrom`, two `fcntl` to go non-blocking, a draining `recvfrom`, two `fcntl` back) and a
//! notify one `sendto`, even when the listener is awake and will look anyway. The futex
//! trigger waits with one `futex(FUTEX_WAIT)` and a notify makes a system call only when
//! the listener is asleep in it. It also holds no file descriptor per notifier or listener.
//! iceoryx2's own semaphore trigger has the same shape, but its timed wait polls
//! (yield, then sleep) instead of blocking, which thousands of idle robots cannot afford.
//!
//! iceoryx2 keeps events pluggable for this: the event-id bit set, the "already notified"
//! short cut and the storage are iceoryx2's (`EventImpl`); this module only supplies the
//! trigger (`HandlerInterface` for notifiers, `WaiterInterface` for listeners).

use core::fmt::Debug;
use core::marker::PhantomData;
use core::mem::MaybeUninit;
use core::ptr::NonNull;
use core::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

use iceoryx2::service::internal::ServiceInternal;
use iceoryx2_bb_elementary_traits::testing::abandonable::Abandonable;
use iceoryx2_bb_elementary_traits::zero_copy_send::ZeroCopySend;
use iceoryx2_bb_lock_free::mpmc::counting_bit_set::RelocatableCountingBitSet;
use iceoryx2_bb_system_types::file_name::FileName;
use iceoryx2_bb_system_types::path::Path;
use iceoryx2_cal::event::common::EventImpl;
use iceoryx2_cal::event::event_state::EventState;
use iceoryx2_cal::event::trigger::{Configuration, HandlerInterface, State, WaiterInterface};
use iceoryx2_cal::event::{
    ListenerCreateError, ListenerWaitError, NotifierNotifyError, NotifierOpenError,
};
use iceoryx2_cal::named_concept::{NamedConceptPathHintRemoveError, NamedConceptRemoveError};
use iceoryx2_cal::shm_allocator::bump_allocator::BumpAllocator;
use iceoryx2_cal::shm_allocator::pool_allocator::PoolAllocator;
use iceoryx2_cal::*;

/// The futex word and the number of listeners blocked on it, in the event's shared memory.
/// `pending` is non-zero from a notify until the listener consumes it.
#[derive(Debug)]
#[repr(C)]
pub struct FutexMgmt {
    pending: AtomicU32,
    sleepers: AtomicU32,
}

// SAFETY: two plain atomics, no pointers: valid at any address in any process.
unsafe impl ZeroCopySend for FutexMgmt {}

type Storage<E> = dynamic_storage::posix_shared_memory::Storage<State<E, FutexMgmt>>;

/// `futex(2)` on a word of a shared mapping (not `FUTEX_PRIVATE`: the waker is another
/// process). Returns the raw result and errno.
fn futex(word: &AtomicU32, op: libc::c_int, value: u32, timeout: Option<Duration>) -> (i64, i32) {
    let ts = timeout.map(|t| libc::timespec {
        tv_sec: t.as_secs().min(i64::MAX as u64) as libc::time_t,
        tv_nsec: t.subsec_nanos() as libc::c_long,
    });
    let ts_ptr = ts
        .as_ref()
        .map_or(core::ptr::null(), |t| t as *const libc::timespec);
    // SAFETY: `word` is a live, aligned u32; the kernel only reads `ts`.
    let r = unsafe {
        libc::syscall(
            libc::SYS_futex,
            word.as_ptr(),
            op,
            value,
            ts_ptr,
            0usize,
            0u32,
        )
    };
    (
        r,
        std::io::Error::last_os_error().raw_os_error().unwrap_or(0),
    )
}

/// A notifier's side: marks the event pending and wakes the listener if it sleeps.
#[derive(Debug)]
pub struct FutexNotifier<E> {
    mgmt: *const FutexMgmt,
    _event: PhantomData<E>,
}

// SAFETY: `mgmt` points into shared memory that the owning iceoryx2 handle keeps mapped
// for this value's whole life; it is only accessed through atomics.
unsafe impl<E> Send for FutexNotifier<E> {}
unsafe impl<E> Sync for FutexNotifier<E> {}

impl<E> Abandonable for FutexNotifier<E> {
    unsafe fn abandon_in_place(_this: NonNull<Self>) {}
}

impl<E: EventState> HandlerInterface<E, FutexMgmt, Storage<E>> for FutexNotifier<E> {
    fn open(
        _name: &FileName,
        _config: &Configuration,
        mgmt: &FutexMgmt,
    ) -> Result<Self, NotifierOpenError> {
        Ok(Self {
            mgmt,
            _event: PhantomData,
        })
    }

    fn notify(&self) -> Result<(), NotifierNotifyError> {
        // SAFETY: see the Send impl.
        let mgmt = unsafe { &*self.mgmt };
        mgmt.pending.store(1, Ordering::SeqCst);
        // Paired with the listener's increment before its last look at `pending`: either it
        // sees the store above, or this load sees it asleep (or about to be).
        if mgmt.sleepers.load(Ordering::SeqCst) > 0 {
            let (r, errno) = futex(&mgmt.pending, libc::FUTEX_WAKE, 1, None);
            if r < 0 {
                tracing::error!("futex wake: {}", std::io::Error::from_raw_os_error(errno));
                return Err(NotifierNotifyError::InternalFailure);
            }
        }
        Ok(())
    }
}

/// A listener's side: blocks in the kernel until a notify or the timeout.
#[derive(Debug)]
pub struct FutexListener<E> {
    mgmt: *const FutexMgmt,
    _event: PhantomData<E>,
}

// SAFETY: as for `FutexNotifier`.
unsafe impl<E> Send for FutexListener<E> {}
unsafe impl<E> Sync for FutexListener<E> {}

impl<E> Abandonable for FutexListener<E> {
    unsafe fn abandon_in_place(_this: NonNull<Self>) {}
}

impl<E> FutexListener<E> {
    fn mgmt(&self) -> &FutexMgmt {
        // SAFETY: see the Send impl.
        unsafe { &*self.mgmt }
    }

    /// Takes a pending notification; true if there was one.
    fn take(&self) -> bool {
        self.mgmt().pending.swap(0, Ordering::SeqCst) != 0
    }

    fn wait_until(&self, deadline: Option<Instant>) -> Result<(), ListenerWaitError> {
        let mgmt = self.mgmt();
        if self.take() {
            return Ok(());
        }
        mgmt.sleepers.fetch_add(1, Ordering::SeqCst);
        let result = loop {
            if self.take() {
                break Ok(());
            }
            let remaining = match deadline {
                Some(d) => match d.checked_duration_since(Instant::now()) {
                    Some(r) if !r.is_zero() => Some(r),
                    _ => break Ok(()),
                },
                None => None,
            };
            let (r, errno) = futex(&mgmt.pending, libc::FUTEX_WAIT, 0, remaining);
            if r < 0 {
                match errno {
                    // The word changed before we slept, or a spurious wake: look again.
                    libc::EAGAIN => {}
                    libc::ETIMEDOUT => break Ok(()),
                    libc::EINTR => break Err(ListenerWaitError::InterruptSignal),
                    e => {
                        tracing::error!("futex wait: {}", std::io::Error::from_raw_os_error(e));
                        break Err(ListenerWaitError::InternalFailure);
                    }
                }
            }
        };
        mgmt.sleepers.fetch_sub(1, Ordering::SeqCst);
        result
    }
}

impl<E: EventState> WaiterInterface<E, FutexMgmt, Storage<E>> for FutexListener<E> {
    const IS_FILE_DESCRIPTOR_BASED: bool = false;

    unsafe fn remove(
        _name: &FileName,
        _config: &Configuration,
    ) -> Result<bool, NamedConceptRemoveError> {
        // Nothing outside the event's storage, which iceoryx2 removes itself.
        Ok(true)
    }

    fn remove_path_hint(_value: &Path) -> Result<(), NamedConceptPathHintRemoveError> {
        Ok(())
    }

    fn create(
        _name: &FileName,
        _config: &Configuration,
        mgmt: &mut MaybeUninit<FutexMgmt>,
    ) -> Result<Self, ListenerCreateError> {
        let mgmt = mgmt.write(FutexMgmt {
            pending: AtomicU32::new(0),
            sleepers: AtomicU32::new(0),
        });
        Ok(Self {
            mgmt,
            _event: PhantomData,
        })
    }

    fn try_wait(&self) -> Result<(), ListenerWaitError> {
        self.take();
        Ok(())
    }

    fn timed_wait(&self, timeout: Duration) -> Result<(), ListenerWaitError> {
        self.wait_until(Some(Instant::now() + timeout))
    }

    fn blocking_wait(&self) -> Result<(), ListenerWaitError> {
        self.wait_until(None)
    }

    fn empty_buffer(&self) -> Result<(), ListenerWaitError> {
        self.take();
        Ok(())
    }
}

/// The event concept built from iceoryx2's generic event and the futex trigger.
pub type FutexEvent = EventImpl<
    RelocatableCountingBitSet,
    FutexMgmt,
    Storage<RelocatableCountingBitSet>,
    FutexNotifier<RelocatableCountingBitSet>,
    FutexListener<RelocatableCountingBitSet>,
>;

/// iceoryx2's `ipc::Service` with [`FutexEvent`] as its event concept; every other concept
/// is the one `ipc::Service` uses.
#[derive(Debug, Clone)]
pub struct Service {}

impl iceoryx2::service::Service for Service {
    type StaticStorage = static_storage::recommended::Ipc;
    type ConfigSerializer = serialize::recommended::Recommended;
    type PersistentDynamicStorage<T: Debug + Send + Sync + ZeroCopySend + 'static> =
        dynamic_storage::recommended::PersistentIpc<T>;
    type Bag = bag::recommended::Recommended;
    type DynamicStorage<T: Debug + Send + Sync + ZeroCopySend + 'static> =
        dynamic_storage::recommended::Ipc<T>;
    type ServiceNameHasher = hash::recommended::Recommended;
    type SharedMemory = shared_memory::recommended::Ipc<PoolAllocator>;
    type ResizableSharedMemory = resizable_shared_memory::recommended::Ipc<PoolAllocator>;
    type Connection = zero_copy_connection::recommended::Ipc;
    type Event = FutexEvent;
    type Monitoring = monitoring::recommended::Ipc;
    type Reactor = reactor::recommended::Ipc;
    type ArcThreadSafetyPolicy<T: Send + Debug + Abandonable> =
        arc_sync_policy::single_threaded::SingleThreaded<T>;
    type BlackboardMgmt<KeyType: Send + Sync + Debug + ZeroCopySend + 'static> =
        dynamic_storage::recommended::Ipc<KeyType>;
    type BlackboardPayload = shared_memory::recommended::Ipc<BumpAllocator>;
    type UniqueId = iceoryx2::unique_id_generator::unique_system_id::UniqueSystemId;
}

impl ServiceInternal<Service> for Service {}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use iceoryx2::prelude::*;

    use crate::{Ipc, cleanup, event_service, node};

    /// A run namespace of its own for each test, removed when the test ends.
    struct Namespace(String);

    impl Namespace {
        fn new(test: &str) -> Self {
            Self(format!("futex-{test}-{}", std::process::id()))
        }
    }

    impl Drop for Namespace {
        fn drop(&mut self) {
            let _ = cleanup::remove_run(&self.0);
        }
    }

    fn listener_and_notifier(
        run: &str,
    ) -> (
        Node<Ipc>,
        iceoryx2::port::listener::Listener<Ipc>,
        iceoryx2::port::notifier::Notifier<Ipc>,
    ) {
        let node = node(run, "test").expect("node");
        let service = event_service(&node, &format!("swarm/{run}/wake"), 2).expect("service");
        let listener = service.listener_builder().create().expect("listener");
        let notifier = service.notifier_builder().create().expect("notifier");
        (node, listener, notifier)
    }

    #[test]
    fn a_listener_blocked_in_a_timed_wait_is_woken_by_a_notify_from_another_thread() {
        let ns = Namespace::new("wake");
        let (_node, listener, _notifier) = listener_and_notifier(&ns.0);
        let run = ns.0.clone();
        let notifying = std::thread::spawn(move || {
            let node = node(&run, "other").expect("node");
            let notifier = event_service(&node, &format!("swarm/{run}/wake"), 2)
                .expect("service")
                .notifier_builder()
                .create()
                .expect("notifier");
            std::thread::sleep(Duration::from_millis(50));
            notifier
                .notify_with_custom_event_id(EventId::new(0))
                .expect("notify");
        });
        let mut ids = Vec::new();
        // Far longer than the notifier's delay: returning woken means the notify did it.
        let woken = listener
            .timed_wait(|a| ids.push(a.id.as_value()), Duration::from_secs(60))
            .expect("wait");
        assert!(woken > 0 && ids == [0], "woken {woken}, ids {ids:?}");
        notifying.join().expect("notifier thread");
    }

    #[test]
    fn a_notify_before_the_wait_is_kept_and_a_second_wait_times_out_empty() {
        let ns = Namespace::new("kept");
        let (_node, listener, notifier) = listener_and_notifier(&ns.0);
        notifier.notify().expect("notify");
        notifier.notify().expect("notify again");
        let woken = listener
            .timed_wait(|_| {}, Duration::from_secs(60))
            .expect("first wait");
        assert!(woken > 0, "a notify made before the wait was lost");
        let woken = listener
            .timed_wait(|_| {}, Duration::from_millis(20))
            .expect("second wait");
        assert_eq!(woken, 0, "nothing pending: the wait ends by its timeout");
    }

    #[test]
    fn notifies_made_while_the_listener_is_busy_end_its_next_wait_at_once() {
        let ns = Namespace::new("busy");
        let (_node, listener, notifier) = listener_and_notifier(&ns.0);
        for _ in 0..1000 {
            notifier.notify().expect("notify");
        }
        let woken = listener
            .timed_wait(|_| {}, Duration::from_secs(60))
            .expect("wait");
        assert!(woken > 0, "the notifies were lost");
        assert_eq!(listener.try_wait(|_| {}).expect("try wait"), 0);
    }
}
