//! Who compiles next: the user's build (a save, an effect toggle: only the newest counts)
//! always before background builds (programs prefetched for the cache), and a background
//! build never starts while a user build is queued or running. Plain data, driven step by
//! step in tests; [`SharedQueue`] adds the lock and wake-ups for the worker threads.

use std::collections::VecDeque;
use std::sync::{Condvar, Mutex};

/// The queue's state.
#[derive(Debug)]
pub struct BuildQueue<T> {
    user: Option<T>,
    user_running: bool,
    background: VecDeque<T>,
    closed: bool,
}

impl<T> Default for BuildQueue<T> {
    fn default() -> Self {
        Self {
            user: None,
            user_running: false,
            background: VecDeque::new(),
            closed: false,
        }
    }
}

impl<T> BuildQueue<T> {
    /// A user build; replaces one still queued (superseded: its reply would be stale).
    pub fn push_user(&mut self, req: T) {
        self.user = Some(req);
    }

    /// A background build, after the others.
    pub fn push_background(&mut self, req: T) {
        self.background.push_back(req);
    }

    /// Drop queued background builds (a new scene makes them useless).
    pub fn clear_background(&mut self) {
        self.background.clear();
    }

    /// The next user build, marking it running.
    pub fn take_user(&mut self) -> Option<T> {
        let req = self.user.take()?;
        self.user_running = true;
        Some(req)
    }

    /// The running user build finished.
    pub fn user_done(&mut self) {
        self.user_running = false;
    }

    /// The next background build, only while no user build waits or runs.
    pub fn take_background(&mut self) -> Option<T> {
        if self.user.is_some() || self.user_running {
            return None;
        }
        self.background.pop_front()
    }

    /// Background builds waiting.
    pub fn background_len(&self) -> usize {
        self.background.len()
    }
}

/// [`BuildQueue`] behind a lock, with a wake-up for the worker threads.
#[derive(Debug)]
pub struct SharedQueue<T> {
    state: Mutex<BuildQueue<T>>,
    changed: Condvar,
}

impl<T> Default for SharedQueue<T> {
    fn default() -> Self {
        Self {
            state: Mutex::new(BuildQueue::default()),
            changed: Condvar::new(),
        }
    }
}

impl<T> SharedQueue<T> {
    /// Change the queue and wake the workers.
    pub fn update(&self, f: impl FnOnce(&mut BuildQueue<T>)) {
        if let Ok(mut q) = self.state.lock() {
            f(&mut q);
        }
        self.changed.notify_all();
    }

    /// Stop: every waiting `wait_*` returns `None`.
    pub fn close(&self) {
        self.update(|q| q.closed = true);
    }

    /// Block until `take` yields a build (or the queue closes).
    fn wait(&self, take: impl Fn(&mut BuildQueue<T>) -> Option<T>) -> Option<T> {
        let mut q = self.state.lock().ok()?;
        loop {
            if q.closed {
                return None;
            }
            if let Some(req) = take(&mut q) {
                return Some(req);
            }
            q = self.changed.wait(q).ok()?;
        }
    }

    /// The user worker's next build.
    pub fn wait_user(&self) -> Option<T> {
        self.wait(BuildQueue::take_user)
    }

    /// The background worker's next build.
    pub fn wait_background(&self) -> Option<T> {
        self.wait(BuildQueue::take_background)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_save_jumps_the_queue_of_background_builds() {
        let mut q = BuildQueue::default();
        for fx in ["ao off", "fog on", "shadows on"] {
            q.push_background(fx);
        }
        assert_eq!(q.take_background(), Some("ao off"), "idle: prefetch runs");
        q.push_user("save 1");
        assert_eq!(q.take_background(), None, "a queued save goes first");
        assert_eq!(q.take_user(), Some("save 1"));
        assert_eq!(q.take_background(), None, "nor while the save compiles");
        q.push_user("save 2");
        q.push_user("save 3");
        q.user_done();
        assert_eq!(q.take_user(), Some("save 3"), "the newest save only");
        q.user_done();
        assert_eq!(q.take_background(), Some("fog on"));
        assert_eq!(q.background_len(), 1);
        q.clear_background();
        assert_eq!(q.take_background(), None);
    }

    #[test]
    fn workers_wake_for_their_own_kind_and_stop_on_close() {
        let q = std::sync::Arc::new(SharedQueue::<u32>::default());
        let bg = {
            let q = q.clone();
            std::thread::spawn(move || q.wait_background())
        };
        q.update(|s| s.push_user(1));
        assert_eq!(q.wait_user(), Some(1));
        // The user build still runs: 7 stays queued (only `take_background` removes it, and
        // it refuses while a user build runs), whatever the woken background worker does.
        let mut queued = 0;
        q.update(|s| {
            s.push_background(7);
            assert!(s.take_background().is_none(), "taken during a user build");
            queued = s.background_len();
        });
        assert_eq!(queued, 1);
        q.update(BuildQueue::user_done);
        assert_eq!(bg.join().expect("join"), Some(7));
        let waiting = {
            let q = q.clone();
            std::thread::spawn(move || q.wait_user())
        };
        q.close();
        assert_eq!(waiting.join().expect("join"), None);
    }
}
