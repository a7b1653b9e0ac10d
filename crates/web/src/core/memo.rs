//! A bounded memo from text to a value made from it once: the canvas backend
//! keeps each label, font and colour it hands to the canvas as a JS string, so that a
//! redraw does not decode it from the wasm's memory again. A 1 s drag's CPU profile at
//! 4× CPU (`scripts/profile-drag.mjs`) spent 224 ms in `TextDecoder.decode` and 57 ms
//! more in wasm-bindgen's string glue, almost all of it for the same ~100 labels, a few
//! fonts and colours in every redraw.

use std::collections::BTreeMap;

/// Text → value, made once per text; forgets everything when `capacity` texts are kept
/// (a hover's changing readouts must not grow it without bound).
#[derive(Debug)]
pub struct Memo<V> {
    kept: BTreeMap<String, V>,
    capacity: usize,
}

impl<V> Memo<V> {
    /// An empty memo that keeps at most `capacity` texts (at least one).
    pub fn new(capacity: usize) -> Self {
        Memo {
            kept: BTreeMap::new(),
            capacity: capacity.max(1),
        }
    }

    /// The value of `text`: the kept one, else `make(text)`, kept.
    pub fn get_or_make(&mut self, text: &str, make: impl FnOnce(&str) -> V) -> &V {
        if !self.kept.contains_key(text) {
            if self.kept.len() >= self.capacity {
                self.kept.clear();
            }
            self.kept.insert(text.to_owned(), make(text));
        }
        &self.kept[text]
    }

    /// How many texts are kept.
    pub fn len(&self) -> usize {
        self.kept.len()
    }

    /// Whether nothing is kept.
    pub fn is_empty(&self) -> bool {
        self.kept.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_text_is_made_once_and_then_reused() {
        let mut made = 0;
        let mut memo = Memo::new(8);
        for _ in 0..3 {
            for label in ["0", "10", "µm"] {
                let v = *memo.get_or_make(label, |t| {
                    made += 1;
                    t.len()
                });
                assert_eq!(v, label.len());
            }
        }
        assert_eq!(made, 3, "three texts, each made once");
        assert_eq!(memo.len(), 3);
    }

    #[test]
    fn a_full_memo_starts_again_instead_of_growing() {
        let mut memo = Memo::new(4);
        for i in 0..100 {
            memo.get_or_make(&i.to_string(), |t| t.to_owned());
            assert!(memo.len() <= 4, "kept {} texts", memo.len());
        }
        // After starting again it still answers with the value of the text asked.
        assert_eq!(memo.get_or_make("99", |_| unreachable!()), "99");
        assert_eq!(memo.get_or_make("7", |t| format!("new {t}")), "new 7");
    }

    #[test]
    fn a_zero_capacity_still_keeps_the_last_text() {
        let mut memo = Memo::new(0);
        assert!(memo.is_empty());
        assert_eq!(*memo.get_or_make("a", |_| 1), 1);
        assert_eq!(*memo.get_or_make("a", |_| 2), 1);
    }
}
