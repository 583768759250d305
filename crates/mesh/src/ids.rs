//! Typed element handles.
//!
//! A mesh is a handful of parallel `u32` arrays; typed handles keep a face
//! index from being used as a vertex index by accident, at no runtime cost.

macro_rules! id_type {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        #[repr(transparent)]
        pub struct $name(pub u32);

        impl $name {
            /// The handle as an index into per-element arrays.
            #[inline]
            pub fn index(self) -> usize {
                self.0 as usize
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, "{}", self.0)
            }
        }
    };
}

id_type!(
    /// A vertex: an index into the position array.
    VertexId
);
id_type!(
    /// A half-edge. Half-edges come in pairs, so `twin(h) = h ^ 1` and `edge(h) = h >> 1`.
    HalfedgeId
);
id_type!(
    /// An undirected edge: the pair of half-edges `2e` and `2e + 1`.
    EdgeId
);
id_type!(
    /// A triangle, in the order of the input triangle list.
    FaceId
);
