//! A small process-wide cache of the most recently used values (the FFT and NUFFT plans): a
//! list under a mutex, most recent first, moved to the front when used and cut to a capacity.

use std::sync::Mutex;

/// The `capacity` most recently used values by key.
pub(crate) struct RecentCache<K, V> {
    entries: Mutex<Vec<(K, V)>>,
    capacity: usize,
}

impl<K: PartialEq, V: Clone> RecentCache<K, V> {
    pub(crate) const fn new(capacity: usize) -> Self {
        RecentCache {
            entries: Mutex::new(Vec::new()),
            capacity,
        }
    }

    /// The value of `key`, made by `make` when it is not cached (outside the lock: two threads
    /// may both make it, and the values are equal).
    pub(crate) fn get_or_make(&self, key: K, make: impl FnOnce() -> V) -> V {
        {
            // A poisoned lock only means another thread panicked; the cached values are immutable.
            let mut c = self.entries.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(i) = c.iter().position(|(k, _)| *k == key) {
                let entry = c.remove(i);
                let value = entry.1.clone();
                c.insert(0, entry);
                return value;
            }
        }
        let value = make();
        let mut c = self.entries.lock().unwrap_or_else(|e| e.into_inner());
        c.insert(0, (key, value.clone()));
        c.truncate(self.capacity);
        value
    }
}

#[cfg(test)]
mod tests {
    use super::RecentCache;
    use std::cell::Cell;

    /// A value is made once while it stays among the `capacity` most recently used, and again
    /// once it has dropped out.
    #[test]
    fn keeps_the_most_recently_used() {
        let cache: RecentCache<u32, u32> = RecentCache::new(2);
        let made = Cell::new(0);
        let get = |k: u32| {
            cache.get_or_make(k, || {
                made.set(made.get() + 1);
                10 * k
            })
        };
        assert_eq!(get(1), 10);
        assert_eq!(get(2), 20);
        assert_eq!(get(1), 10); // 1 is now the most recent, 2 the least
        assert_eq!(made.get(), 2);
        assert_eq!(get(3), 30); // drops 2
        assert_eq!(made.get(), 3);
        assert_eq!(get(1), 10);
        assert_eq!(made.get(), 3);
        assert_eq!(get(2), 20);
        assert_eq!(made.get(), 4);
    }
}
