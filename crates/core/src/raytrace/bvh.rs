//! A bounding-volume hierarchy of axis-aligned boxes: built by splitting
//! the items at the median of their centres along the longest axis of
//! the centres' box, traversed nearest box first with the best hit so far
//! as the bound. (Our own: the scene's items are patches whose exact test
//! is far dearer than a box test, so a simple, balanced tree does.)

use alloc::vec::Vec;
use glam::DVec3;

use super::Ray;

/// An axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Aabb {
    /// The smallest corner.
    pub min: DVec3,
    /// The largest corner.
    pub max: DVec3,
}

impl Aabb {
    /// The box of no points.
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::INFINITY,
        max: DVec3::NEG_INFINITY,
    };

    /// The box of `points`.
    pub fn of(points: impl IntoIterator<Item = DVec3>) -> Aabb {
        points.into_iter().fold(Aabb::EMPTY, |b, p| Aabb {
            min: b.min.min(p),
            max: b.max.max(p),
        })
    }

    /// The box of both.
    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb {
            min: self.min.min(o.min),
            max: self.max.max(o.max),
        }
    }

    /// The box widened by `d` on every side.
    pub fn widened(&self, d: f64) -> Aabb {
        Aabb {
            min: self.min - DVec3::splat(d),
            max: self.max + DVec3::splat(d),
        }
    }

    /// Its centre.
    pub fn centre(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    /// The ray parameters where the ray is inside the box, clipped to
    /// `[0, t_max]` (the slab test), if any.
    pub fn enter(&self, ray: &Ray, inv: DVec3, t_max: f64) -> Option<f64> {
        let o = ray.origin();
        let a = (self.min - o) * inv;
        let b = (self.max - o) * inv;
        // a zero direction component: NaN where the origin is on a slab's
        // plane, handled by max/min ignoring it only if inside
        let lo = a.min(b);
        let hi = a.max(b);
        let mut t0 = 0.0f64;
        let mut t1 = t_max;
        for k in 0..3 {
            if inv[k].is_infinite() {
                if o[k] < self.min[k] || o[k] > self.max[k] {
                    return None;
                }
                continue;
            }
            t0 = t0.max(lo[k]);
            t1 = t1.min(hi[k]);
        }
        (t0 <= t1).then_some(t0)
    }
}

/// A node: its box, and its children or its items.
#[derive(Clone, Debug)]
enum Node {
    Inner {
        bounds: Aabb,
        left: u32,
        right: u32,
    },
    Leaf {
        bounds: Aabb,
        first: u32,
        count: u32,
    },
}

impl Node {
    fn bounds(&self) -> &Aabb {
        match self {
            Node::Inner { bounds, .. } | Node::Leaf { bounds, .. } => bounds,
        }
    }
}

/// The most items a leaf holds.
const LEAF: usize = 2;

/// A hierarchy over items given by their boxes.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Item indices, leaf by leaf.
    order: Vec<u32>,
    /// The items' boxes, in the same order.
    boxes: Vec<Aabb>,
}

impl Bvh {
    /// The hierarchy of the items with boxes `boxes`.
    pub fn new(boxes: &[Aabb]) -> Bvh {
        let mut b = Bvh {
            nodes: Vec::with_capacity(2 * boxes.len()),
            order: (0..boxes.len() as u32).collect(),
            boxes: Vec::new(),
        };
        if !boxes.is_empty() {
            b.build(boxes, 0, boxes.len());
        }
        b.boxes = b.order.iter().map(|i| boxes[*i as usize]).collect();
        b
    }

    fn build(&mut self, boxes: &[Aabb], start: usize, end: usize) -> u32 {
        let bounds = self.order[start..end]
            .iter()
            .fold(Aabb::EMPTY, |a, i| a.union(&boxes[*i as usize]));
        let at = self.nodes.len() as u32;
        if end - start <= LEAF {
            self.nodes.push(Node::Leaf {
                bounds,
                first: start as u32,
                count: (end - start) as u32,
            });
            return at;
        }
        let centres = Aabb::of(
            self.order[start..end]
                .iter()
                .map(|i| boxes[*i as usize].centre()),
        );
        let ext = centres.max - centres.min;
        let axis = if ext.x >= ext.y && ext.x >= ext.z {
            0
        } else if ext.y >= ext.z {
            1
        } else {
            2
        };
        let mid = (start + end) / 2;
        self.order[start..end].select_nth_unstable_by(mid - start, |a, b| {
            boxes[*a as usize].centre()[axis].total_cmp(&boxes[*b as usize].centre()[axis])
        });
        self.nodes.push(Node::Leaf {
            bounds,
            first: 0,
            count: 0,
        });
        let left = self.build(boxes, start, mid);
        let right = self.build(boxes, mid, end);
        self.nodes[at as usize] = Node::Inner {
            bounds,
            left,
            right,
        };
        at
    }

    /// Calls `test(item, t_max)` for the items whose boxes the ray enters
    /// before `t_max` (and only those), nearest box first; `test` returns a new, smaller
    /// bound when it finds a hit. Returns the last bound.
    pub fn traverse(
        &self,
        ray: &Ray,
        mut t_max: f64,
        mut test: impl FnMut(u32, f64) -> Option<f64>,
    ) -> f64 {
        if self.nodes.is_empty() {
            return t_max;
        }
        let inv = DVec3::ONE / ray.direction();
        let mut stack: Vec<u32> = Vec::with_capacity(64);
        stack.push(0);
        while let Some(n) = stack.pop() {
            let node = &self.nodes[n as usize];
            if node.bounds().enter(ray, inv, t_max).is_none() {
                continue;
            }
            match *node {
                Node::Leaf { first, count, .. } => {
                    for k in first..first + count {
                        if self.boxes[k as usize].enter(ray, inv, t_max).is_none() {
                            continue;
                        }
                        if let Some(t) = test(self.order[k as usize], t_max) {
                            t_max = t_max.min(t);
                        }
                    }
                }
                Node::Inner { left, right, .. } => {
                    let tl = self.nodes[left as usize].bounds().enter(ray, inv, t_max);
                    let tr = self.nodes[right as usize].bounds().enter(ray, inv, t_max);
                    // the nearer child on top
                    match (tl, tr) {
                        (Some(a), Some(b)) if a <= b => stack.extend([right, left]),
                        (Some(_), Some(_)) => stack.extend([left, right]),
                        (Some(_), None) => stack.push(left),
                        (None, Some(_)) => stack.push(right),
                        (None, None) => {}
                    }
                }
            }
        }
        t_max
    }

    /// The number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether it has no items.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tree_visits_what_brute_force_hits() {
        // a grid of unit boxes; rays in many directions
        let boxes: Vec<Aabb> = (0..200)
            .map(|k| {
                let p = DVec3::new(
                    (k % 10) as f64 * 2.0,
                    ((k / 10) % 5) as f64 * 2.0,
                    (k / 50) as f64 * 2.0,
                );
                Aabb {
                    min: p,
                    max: p + DVec3::ONE,
                }
            })
            .collect();
        let bvh = Bvh::new(&boxes);
        for i in 0..50 {
            let a = i as f64 * 0.37;
            let dir = DVec3::new(a.cos(), a.sin(), 0.3 * (a * 1.7).sin());
            let ray = Ray::new(DVec3::new(9.0, 4.5, 3.5) - dir * 30.0, dir).unwrap();
            let inv = DVec3::ONE / dir;
            let mut seen = Vec::new();
            bvh.traverse(&ray, f64::INFINITY, |k, _| {
                seen.push(k);
                None
            });
            seen.sort_unstable();
            let want: Vec<u32> = (0..boxes.len() as u32)
                .filter(|k| boxes[*k as usize].enter(&ray, inv, f64::INFINITY).is_some())
                .collect();
            assert_eq!(seen, want);
        }
        // with a bound from the first hit only nearer boxes are tested
        let ray = Ray::new(DVec3::new(-5.0, 0.5, 0.5), DVec3::X).unwrap();
        let mut tested = Vec::new();
        bvh.traverse(&ray, f64::INFINITY, |k, _| {
            tested.push(k);
            Some(5.5)
        });
        assert!(tested.len() <= 2, "{tested:?}");
        assert!(Bvh::new(&[]).is_empty());
    }
}
