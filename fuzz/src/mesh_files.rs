//! The OBJ and glTF/GLB readers (and the writers on what they read): a
//! file is read into a valid mesh or refused with an error, never a panic,
//! and what is read writes and reads back with the same faces.

use casteljau::mesh::io::{read_gltf, read_mesh, read_obj, write_glb, write_obj};

use crate::{finite, ok};

/// Runs one input: the first byte picks the reader, the rest is the file.
pub fn run(data: &[u8]) {
    let Some((&tag, file)) = data.split_first() else {
        return;
    };
    let read = match tag % 3 {
        0 => read_obj(file),
        1 => read_gltf(file),
        _ => read_mesh(file),
    };
    let Some(f) = ok(read) else { return };
    let m = &f.mesh;
    finite("mesh positions", m.positions());
    let n = m.positions().len();
    assert!(
        m.triangles().iter().flatten().all(|&i| (i as usize) < n),
        "an index out of range"
    );
    if let Some(normals) = m.normals() {
        assert_eq!(normals.len(), n);
        finite("mesh normals", normals);
    }
    if let Some(uvs) = m.uvs() {
        assert_eq!(uvs.len(), n);
        finite("mesh texture coordinates", uvs);
    }
    let obj = write_obj(m);
    let back =
        read_obj(obj.as_bytes()).unwrap_or_else(|e| panic!("written OBJ does not read back: {e}"));
    assert_eq!(
        back.mesh.triangles().len(),
        m.triangles().len(),
        "OBJ round trip lost faces"
    );
    if let Some(glb) = ok(write_glb(m)) {
        let back =
            read_gltf(&glb).unwrap_or_else(|e| panic!("written GLB does not read back: {e}"));
        assert_eq!(
            back.mesh.triangles().len(),
            m.triangles().len(),
            "GLB round trip lost faces"
        );
    }
}
