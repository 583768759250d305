//! Fill-reducing elimination order for the biharmonic factorisation.
//!
//! Why: Q = Lᵀ M⁻¹ L couples each vertex to its 2-ring, and faer's AMD on that graph
//! leaves a factor about 19 times denser than Q on icospheres. Meshes have small
//! separators (a plane cuts a surface along a curve of O(√V) vertices), so nested
//! dissection bounds fill by O(V log V) and work by O(V^1.5), with large dense
//! supernodes. Measured (docs/EMD.md): 6–11% less fill than AMD on uniform
//! icospheres, but 36–43% more on the crowded conformal spheres of real meshes (and
//! worse still bisecting a folded surface such as the brain), so it is an option and
//! AMD the default.
//!
//! Algorithm (recursive coordinate bisection on the sphere positions): split a part at
//! the median of its widest coordinate (ties by vertex index), take as separator the
//! vertices of the lower half that have a Q-neighbour in the upper half, order the
//! rest of the lower half, then the upper half, recursively, and put the separator
//! last. Parts of at most [`LEAF`] vertices keep ascending index order. The result
//! depends only on the input (the recursion is sequential).

/// Parts this small are not dissected further.
const LEAF: usize = 96;

/// Elimination order of a symmetric pattern given as full compressed rows:
/// `order[k]` is the vertex eliminated k-th.
pub(crate) fn nested_dissection(
    points: &[[f64; 3]],
    offsets: &[usize],
    cols: &[u32],
) -> Vec<usize> {
    let n = points.len();
    let mut label = vec![0u32; n];
    let mut next_label = 1u32;
    let mut vertices: Vec<u32> = (0..n as u32).collect();
    let mut order = vec![0u32; n];
    let mut stack: Vec<(usize, usize, usize)> = vec![(0, n, 0)];
    // Each task orders vertices[lo..hi] into order[out..out + (hi - lo)].
    while let Some((lo, hi, out)) = stack.pop() {
        let part = &mut vertices[lo..hi];
        if part.len() <= LEAF {
            part.sort_unstable();
            order[out..out + part.len()].copy_from_slice(part);
            continue;
        }
        let axis = widest_axis(points, part);
        let key = |v: &u32| (points[*v as usize][axis], *v);
        let mid = part.len() / 2;
        part.select_nth_unstable_by(mid, |a, b| key(a).partial_cmp(&key(b)).unwrap());
        let (lower, upper) = part.split_at_mut(mid);
        let upper_label = next_label;
        next_label = next_label.wrapping_add(1).max(1);
        for &v in upper.iter() {
            label[v as usize] = upper_label;
        }
        // Separator: lower vertices with a neighbour in the upper half, moved to the end.
        let crosses = |v: u32| {
            let v = v as usize;
            cols[offsets[v]..offsets[v + 1]]
                .iter()
                .any(|&u| label[u as usize] == upper_label)
        };
        let mut keep = 0;
        for i in 0..lower.len() {
            if !crosses(lower[i]) {
                lower.swap(keep, i);
                keep += 1;
            }
        }
        let separator = &mut lower[keep..];
        separator.sort_unstable();
        let (sep_len, upper_len) = (separator.len(), upper.len());
        let end = out + (hi - lo);
        order[end - sep_len..end].copy_from_slice(separator);
        stack.push((lo + mid, hi, out + keep));
        stack.push((lo, lo + keep, out));
        debug_assert_eq!(keep + upper_len + sep_len, hi - lo);
    }
    order.into_iter().map(|v| v as usize).collect()
}

fn widest_axis(points: &[[f64; 3]], part: &[u32]) -> usize {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &v in part {
        let p = points[v as usize];
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (0..3)
        .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])).then(b.cmp(&a)))
        .unwrap()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_is_a_permutation_with_separators_last() {
        // A 40 x 40 grid graph (4-neighbours) embedded in the plane z = 0.
        let side = 40;
        let n = side * side;
        let points: Vec<[f64; 3]> = (0..n)
            .map(|i| [(i % side) as f64, (i / side) as f64, 0.0])
            .collect();
        let mut offsets = vec![0];
        let mut cols = Vec::new();
        for i in 0..n {
            let (x, y) = (i % side, i / side);
            for (dx, dy) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                if (0..side as i64).contains(&nx) && (0..side as i64).contains(&ny) {
                    cols.push((ny as usize * side + nx as usize) as u32);
                }
            }
            offsets.push(cols.len());
        }
        let order = nested_dissection(&points, &offsets, &cols);
        let mut seen = order.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..n).collect::<Vec<_>>());
        // The top-level separator (the last vertices) is one grid column wide.
        let last: Vec<usize> = order[n - side..].to_vec();
        let column = last.iter().all(|v| v % side == last[0] % side);
        let row = last.iter().all(|v| v / side == last[0] / side);
        assert!(column || row, "{last:?}");
        assert_eq!(order, nested_dissection(&points, &offsets, &cols));
    }
}
