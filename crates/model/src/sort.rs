//! Sorting by an `f64` key, with one copy of the sort in the whole program.
//!
//! `slice::sort_by` is generic over its comparison closure: every call site with a
//! closure of its own compiles a sort of its own (driftsort, ~6 KB of wasm each). The
//! page's wasm had nine of them, 50 KB of its code (by the name section of a build
//! without wasm-opt). Here the one sort is [`order`], of indices by their keys
//! (non-generic); the generic part left at each call site is the key and the gather.
//!
//! Order: ascending by [`f64::total_cmp`] (−NaN < −∞ < … < −0 < +0 < … < +∞ < +NaN),
//! stable (equal keys keep their order). Descending sorts by the negated key, which
//! reverses the total order exactly, so ties keep their order there too, as
//! `sort_by(|a, b| key(b).total_cmp(&key(a)))` does.

/// The indices of `keys` in ascending total order, ties in index order.
#[inline(never)]
pub fn order(keys: &[f64]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..keys.len()).collect();
    idx.sort_by(|&a, &b| keys[a].total_cmp(&keys[b]));
    idx
}

/// Sort `v` by `key`, ascending and stable (as `v.sort_by(|a, b| key(a).total_cmp(&key(b)))`).
pub fn by_key<T: Copy>(v: &mut [T], key: impl Fn(&T) -> f64) {
    let keys: Vec<f64> = v.iter().map(key).collect();
    gather(v, &order(&keys));
}

/// Sort `v` by `key`, descending and stable (as `v.sort_by(|a, b| key(b).total_cmp(&key(a)))`).
pub fn by_key_descending<T: Copy>(v: &mut [T], key: impl Fn(&T) -> f64) {
    by_key(v, |x| -key(x));
}

fn gather<T: Copy>(v: &mut [T], order: &[usize]) {
    let sorted: Vec<T> = order.iter().map(|&i| v[i]).collect();
    v.copy_from_slice(&sorted);
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn ascending_keeps_ties_in_order() {
        let mut v = vec![(2.0, 'a'), (1.0, 'b'), (2.0, 'c'), (-0.0, 'd'), (0.0, 'e')];
        by_key(&mut v, |p| p.0);
        let tags: String = v.iter().map(|p| p.1).collect();
        assert_eq!(tags, "debac");
    }

    #[test]
    fn descending_keeps_ties_in_order() {
        let mut v = vec![(2.0, 'a'), (1.0, 'b'), (2.0, 'c'), (f64::NAN, 'd')];
        by_key_descending(&mut v, |p| p.0);
        let tags: String = v.iter().map(|p| p.1).collect();
        assert_eq!(tags, "dacb");
    }

    fn any_f64() -> impl Strategy<Value = f64> {
        prop_oneof![
            4 => -1e3f64..1e3,
            1 => Just(0.0),
            1 => Just(-0.0),
            1 => Just(f64::INFINITY),
            1 => Just(f64::NEG_INFINITY),
            1 => Just(f64::NAN),
            1 => Just(-f64::NAN),
        ]
    }

    proptest! {
        /// The same order, bit for bit, as the standard library's stable sort with the
        /// comparison it replaces; keys are rounded so that ties happen.
        #[test]
        fn matches_sort_by(xs in prop::collection::vec(any_f64(), 0..60)) {
            let tagged: Vec<(f64, usize)> =
                xs.iter().map(|x| (x.round(), 0)).enumerate().map(|(i, (x, _))| (x, i)).collect();
            let bits = |v: &[(f64, usize)]| v.iter().map(|p| (p.0.to_bits(), p.1)).collect::<Vec<_>>();

            let mut ours = tagged.clone();
            by_key(&mut ours, |p| p.0);
            let mut std = tagged.clone();
            std.sort_by(|a, b| a.0.total_cmp(&b.0));
            prop_assert_eq!(bits(&ours), bits(&std));

            let mut ours = tagged.clone();
            by_key_descending(&mut ours, |p| p.0);
            let mut std = tagged;
            std.sort_by(|a, b| b.0.total_cmp(&a.0));
            prop_assert_eq!(bits(&ours), bits(&std));
        }
    }
}
