//! A material as a scene file spells it.
//!
//! [`Material::Mirror`] has no fields, and serde does not apply
//! `deny_unknown_fields` to a unit variant of an internally tagged enum:
//! `{"type": "mirror", "albedo": ...}` would be taken without a word. Here the
//! mirror is a variant with no fields, which refuses any, and [`Material`] is read
//! through this type (`#[serde(from = ...)]`).

use glam::DVec3;
use serde::Deserialize;

use super::Material;

/// [`Material`], as read from JSON.
#[derive(Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub(crate) enum MaterialFile {
    Diffuse { albedo: DVec3 },
    Mirror {},
    Glass { ior: f64 },
    Textured { texture: usize },
}

impl From<MaterialFile> for Material {
    fn from(read: MaterialFile) -> Self {
        match read {
            MaterialFile::Diffuse { albedo } => Material::Diffuse { albedo },
            MaterialFile::Mirror {} => Material::Mirror,
            MaterialFile::Glass { ior } => Material::Glass { ior },
            MaterialFile::Textured { texture } => Material::Textured { texture },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(json: &str) -> Result<Material, String> {
        serde_json::from_str::<Material>(json).map_err(|e| e.to_string())
    }

    #[test]
    fn every_material_refuses_fields_it_does_not_have() {
        for json in [
            r#"{"type": "mirror", "albedo": [1, 1, 1]}"#,
            r#"{"type": "mirror", "ior": 1.5}"#,
            r#"{"type": "diffuse", "albedo": [1, 1, 1], "ior": 1.5}"#,
            r#"{"type": "glass", "ior": 1.5, "albedo": [1, 1, 1]}"#,
        ] {
            let error = read(json).unwrap_err();
            assert!(error.contains("unknown field"), "{json}: {error}");
        }
    }

    #[test]
    fn every_material_reads_as_the_describe_output_writes_it() {
        for material in [
            Material::Mirror,
            Material::Glass { ior: 1.3 },
            Material::Diffuse {
                albedo: DVec3::new(0.1, 0.2, 0.3),
            },
        ] {
            let json = serde_json::to_string(&material).unwrap();
            assert_eq!(read(&json), Ok(material), "{json}");
        }
        assert_eq!(
            serde_json::to_string(&Material::Mirror).unwrap(),
            r#"{"type":"mirror"}"#
        );
    }
}
