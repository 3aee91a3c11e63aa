//! The shadow query keeps what it computed for the first light, and asking about
//! another light (an area light asks about many points) neither rebuilds that nor
//! allocates.

// A global allocator can only be written with `unsafe`; this test needs one to
// count.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use common::{DVec3, Material, Sphere};
use stage8_indirect::packed::Packed;

/// The system allocator, counting the allocations made.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the layout is passed on unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was allocated by the system allocator with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

#[test]
fn shadow_queries_about_many_lights_do_not_allocate() {
    let list: Vec<Sphere> = (0..9)
        .map(|i| {
            let center = DVec3::new(f64::from(i) * 7.0 - 30.0, 0.0, -20.0);
            Sphere::new("", center, 3.0, Material::Mirror)
        })
        .collect();
    let spheres = Packed::of(&list);
    let point = DVec3::new(0.0, -10.0, -20.0);
    let first = DVec3::new(0.0, 30.0, 0.0);
    let mut blocked = spheres.any_between(first, point); // builds the cache
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    for i in 0..1000 {
        let light = DVec3::new(f64::from(i % 50) - 25.0, 30.0, f64::from(i / 50));
        blocked ^= spheres.any_between(light, point);
        blocked ^= spheres.any_between(first, point);
    }
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    assert_eq!(after - before, 0, "allocations during 2000 shadow queries");
    std::hint::black_box(blocked);
}
