// The 3D view: screen-space thick lines, round points and lit triangles,
// drawn with a depth buffer into an offscreen target, then copied into
// the editor's frame by a full-screen triangle.

struct Uniforms {
    view_proj: mat4x4<f32>,
    // viewport size in pixels (xy)
    viewport: vec4<f32>,
    // direction towards the light (xyz)
    light: vec4<f32>,
    // the camera's position (xyz)
    eye: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

struct ColorOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) corner: vec2<f32>,
};

fn clip_of(p: vec3<f32>) -> vec4<f32> {
    var c = u.view_proj * vec4<f32>(p, 1.0);
    c.w = max(c.w, 1e-4);
    return c;
}

// One segment per instance: a.xyz, a.w = width in pixels; b.xyz.
@vertex
fn line_vs(
    @builtin(vertex_index) vi: u32,
    @location(0) a: vec4<f32>,
    @location(1) b: vec4<f32>,
    @location(2) color: vec4<f32>,
) -> ColorOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(0.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(0.0, 1.0),
    );
    let c = corners[vi];
    // the segment clipped to the near plane (z = 0 in clip space) before
    // the division by w: a point behind the camera has no screen position,
    // and a line to it would be drawn across the view at a false depth
    var ca = u.view_proj * vec4<f32>(a.xyz, 1.0);
    var cb = u.view_proj * vec4<f32>(b.xyz, 1.0);
    var out: ColorOut;
    out.color = color;
    out.corner = c;
    if (ca.z < 0.0 && cb.z < 0.0) {
        // wholly behind: a degenerate quad outside the view
        out.pos = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        return out;
    }
    if (ca.z < 0.0) {
        ca = mix(ca, cb, ca.z / (ca.z - cb.z));
    } else if (cb.z < 0.0) {
        cb = mix(cb, ca, cb.z / (cb.z - ca.z));
    }
    ca.w = max(ca.w, 1e-6);
    cb.w = max(cb.w, 1e-6);
    let px = u.viewport.xy;
    var dir = (cb.xy / cb.w - ca.xy / ca.w) * px;
    if (length(dir) < 1e-6) {
        dir = vec2<f32>(1.0, 0.0);
    }
    dir = normalize(dir);
    let normal = vec2<f32>(-dir.y, dir.x);
    // half the width on each side, and a half-width cap at both ends
    let offset = (normal * c.y + dir * (c.x * 2.0 - 1.0)) * a.w / px;
    var base = ca;
    if (c.x > 0.5) {
        base = cb;
    }
    out.pos = vec4<f32>(base.xy + offset * base.w, base.z, base.w);
    return out;
}

@fragment
fn color_fs(in: ColorOut) -> @location(0) vec4<f32> {
    return in.color;
}

// One round point per instance: centre.xyz, centre.w = diameter in pixels.
@vertex
fn dot_vs(
    @builtin(vertex_index) vi: u32,
    @location(0) centre: vec4<f32>,
    @location(1) color: vec4<f32>,
) -> ColorOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let c = corners[vi];
    let cc = clip_of(centre.xyz);
    var out: ColorOut;
    if (cc.z < 0.0) {
        // behind the camera: nothing
        out.pos = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        out.color = color;
        out.corner = c;
        return out;
    }
    // points sit slightly in front of the lines through them
    out.pos = vec4<f32>(cc.xy + c * centre.w / u.viewport.xy * cc.w, cc.z - 2e-4 * cc.w, cc.w);
    out.color = color;
    out.corner = c;
    return out;
}

@fragment
fn dot_fs(in: ColorOut) -> @location(0) vec4<f32> {
    let r = length(in.corner);
    if (r > 1.0) {
        discard;
    }
    // a dark rim makes points readable on any background
    let rim = smoothstep(0.7, 0.85, r);
    return vec4<f32>(mix(in.color.rgb, in.color.rgb * 0.35, rim), 1.0);
}

struct MeshOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) color: vec4<f32>,
    // the normal (xyz) and the zebra flag (w: 1 for stripes)
    @location(1) normal: vec4<f32>,
    @location(2) world: vec3<f32>,
};

@vertex
fn mesh_vs(
    @location(0) pos: vec4<f32>,
    @location(1) normal: vec4<f32>,
    @location(2) color: vec4<f32>,
) -> MeshOut {
    var out: MeshOut;
    out.pos = u.view_proj * vec4<f32>(pos.xyz, 1.0);
    out.color = color;
    out.normal = normal;
    out.world = pos.xyz;
    return out;
}

@fragment
fn mesh_fs(in: MeshOut) -> @location(0) vec4<f32> {
    var n = normalize(in.normal.xyz);
    if (in.normal.w > 0.5) {
        // zebra stripes: the view ray reflected in the surface, against
        // light tubes parallel to the z axis all around; the stripes
        // follow the reflected ray's angle about the axis, so that they
        // run across a join as its normals (G1) and curvature (G2) do
        let view = normalize(in.world - u.eye.xyz);
        if (dot(n, view) > 0.0) {
            n = -n;
        }
        let r = reflect(view, n);
        let angle = atan2(r.y, r.x) / 3.14159265;
        let stripe = step(0.5, fract(angle * 8.0));
        let shade = mix(0.08, 0.95, stripe);
        return vec4<f32>(vec3<f32>(shade), 1.0);
    }
    // two-sided diffuse lighting with an ambient term
    let diffuse = abs(dot(n, normalize(u.light.xyz)));
    return vec4<f32>(in.color.rgb * (0.3 + 0.7 * diffuse), in.color.a);
}

// The copy into the editor's frame.
@group(0) @binding(0) var blit_texture: texture_2d<f32>;
@group(0) @binding(1) var blit_sampler: sampler;

struct BlitOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn blit_vs(@builtin(vertex_index) vi: u32) -> BlitOut {
    let x = f32(i32(vi & 1u) * 4 - 1);
    let y = f32(i32(vi >> 1u) * 4 - 1);
    var out: BlitOut;
    out.pos = vec4<f32>(x, y, 0.0, 1.0);
    out.uv = vec2<f32>((x + 1.0) * 0.5, (1.0 - y) * 0.5);
    return out;
}

@fragment
fn blit_fs(in: BlitOut) -> @location(0) vec4<f32> {
    return textureSampleLevel(blit_texture, blit_sampler, in.uv, 0.0);
}
