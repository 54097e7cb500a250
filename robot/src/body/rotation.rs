//! Quarter-turn rotations as integer matrices: every orientation in a body is one, so
//! orientations compose exactly (no trigonometry, no drift).

/// A 3x3 integer rotation matrix (row-major), a product of quarter turns.
pub type Mat3i = [[i32; 3]; 3];

/// Quarter turns about +z.
pub fn rot_z(k: u8) -> Mat3i {
    let (c, s) = cos_sin(k);
    [[c, -s, 0], [s, c, 0], [0, 0, 1]]
}

/// Quarter turns about +x.
pub fn rot_x(k: u8) -> Mat3i {
    let (c, s) = cos_sin(k);
    [[1, 0, 0], [0, c, -s], [0, s, c]]
}

fn cos_sin(k: u8) -> (i32, i32) {
    match k % 4 {
        0 => (1, 0),
        1 => (0, 1),
        2 => (-1, 0),
        _ => (0, -1),
    }
}

/// Matrix product `a * b`.
pub fn mat_mul(a: &Mat3i, b: &Mat3i) -> Mat3i {
    let mut out = [[0; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            out[r][c] = (0..3).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    out
}
