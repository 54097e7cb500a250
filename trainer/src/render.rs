//! A picture of a body: top view (x right, y up) and side view (x right, z up), in SVG.
//!
//! Every box of the body's geometry at the zero pose is drawn as its outline in the view
//! (boxes are axis-aligned in the core frame: orientations are quarter turns), nearer boxes
//! over farther ones; hinge joint axes are drawn as short lines; an arrow marks the core's
//! front (+x, where its camera looks).

use robot::body::{Body, Descriptors, Module, ModuleGeometry, ModuleKind};
use std::fmt::Write;

const SCALE: f64 = 1000.0; // pixels per metre
const PAD: f64 = 30.0;

/// Fill colour of a box: a hinge's frame rides on its parent's link, its servo on its own.
fn colour(module: &Module, link: usize) -> &'static str {
    match module.kind {
        ModuleKind::Core => "#f2c94c",
        ModuleKind::Brick => "#5b8def",
        ModuleKind::Hinge if Some(link) == module.hinge_index.map(|h| h + 1) => "#f2994a",
        ModuleKind::Hinge => "#eb5757",
    }
}

/// The SVG text of a top and a side view of `body`, titled `title`.
pub fn body_svg(body: &Body, title: &str) -> String {
    let geom = ModuleGeometry::of(body);
    let modules = body.modules();
    // Bounds over all boxes.
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for b in &geom.boxes {
        let h = b.aabb_half_extents();
        for k in 0..3 {
            lo[k] = lo[k].min(b.center[k] - h[k]);
            hi[k] = hi[k].max(b.center[k] + h[k]);
        }
    }
    let w = (hi[0] - lo[0]) * SCALE;
    let top_h = (hi[1] - lo[1]) * SCALE;
    let side_h = (hi[2] - lo[2]) * SCALE;
    let width = (w + 2.0 * PAD).max(320.0);
    let height = top_h + side_h + 4.0 * PAD + 40.0;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let d = Descriptors::of(body);
    let _ = writeln!(
        svg,
        r#"<text x="{PAD}" y="18">{} — {} modules ({} hinges, {} bricks), class {}</text>"#,
        escape(title),
        d.modules,
        d.hinges,
        d.bricks,
        d.class()
    );
    // (label, vertical axis, depth axis, top of the view in pixels); x is always horizontal.
    let views = [
        ("top view (x right, y up)", 1usize, 2usize, 40.0 + PAD),
        ("side view (x right, z up)", 2, 1, 40.0 + 2.0 * PAD + top_h + 20.0),
    ];
    for (label, vert, depth, y0) in views {
        let _ = writeln!(
            svg,
            r##"<text x="{PAD}" y="{:.1}" fill="#555">{label}</text>"##,
            y0 - 8.0
        );
        let mut order: Vec<usize> = (0..geom.boxes.len()).collect();
        // Farther first: the top view looks down (-z), the side view looks along +y.
        order.sort_by(|&a, &b| {
            let (ca, cb) = (geom.boxes[a].center[depth], geom.boxes[b].center[depth]);
            if depth == 2 {
                ca.total_cmp(&cb)
            } else {
                cb.total_cmp(&ca)
            }
        });
        for i in order {
            let b = &geom.boxes[i];
            let e = b.aabb_half_extents();
            let x = PAD + (b.center[0] - e[0] - lo[0]) * SCALE;
            let y = y0 + (hi[vert] - (b.center[vert] + e[vert])) * SCALE;
            let _ = writeln!(
                svg,
                r##"<rect x="{x:.1}" y="{y:.1}" width="{:.1}" height="{:.1}" fill="{}" stroke="#333" stroke-width="0.8"/>"##,
                2.0 * e[0] * SCALE,
                2.0 * e[vert] * SCALE,
                colour(&modules[b.module], b.link)
            );
        }
        for h in &geom.hinges {
            let p = |s: f64| {
                (
                    PAD + (h.anchor[0] + s * h.axis[0] * 0.03 - lo[0]) * SCALE,
                    y0 + (hi[vert] - (h.anchor[vert] + s * h.axis[vert] * 0.03)) * SCALE,
                )
            };
            let ((x1, y1), (x2, y2)) = (p(-1.0), p(1.0));
            let _ = writeln!(
                svg,
                r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="#222" stroke-width="2" stroke-dasharray="4 2"/>"##
            );
        }
        // The core's front.
        let (cx, cy) = (PAD + (0.0 - lo[0]) * SCALE, y0 + (hi[vert] - 0.0) * SCALE);
        let _ = writeln!(
            svg,
            r##"<line x1="{cx:.1}" y1="{cy:.1}" x2="{:.1}" y2="{cy:.1}" stroke="#000" stroke-width="2" marker-end="url(#arrow)"/>"##,
            cx + 0.06 * SCALE
        );
    }
    let _ = writeln!(
        svg,
        r##"<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="6" markerHeight="6" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#000"/></marker></defs>"##
    );
    let legend = [
        ("core", "#f2c94c"),
        ("brick", "#5b8def"),
        ("hinge frame", "#eb5757"),
        ("hinge servo", "#f2994a"),
    ];
    for (k, (name, c)) in legend.iter().enumerate() {
        let x = PAD + k as f64 * 110.0;
        let y = height - 14.0;
        let _ = writeln!(
            svg,
            r##"<rect x="{x}" y="{:.1}" width="10" height="10" fill="{c}" stroke="#333"/><text x="{:.1}" y="{y:.1}">{name}</text>"##,
            y - 9.0,
            x + 14.0
        );
    }
    svg.push_str("</svg>\n");
    svg
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}
