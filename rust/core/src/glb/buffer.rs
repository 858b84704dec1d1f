//! The binary chunk of a GLB and the accessors into it: each array gets its own buffer view,
//! 4-byte aligned, little-endian, in the order it was added.

use gltf_json as json;
use json::accessor::{ComponentType, GenericComponentType, Type};
use json::validation::{Checked::Valid, USize64};
use json::{Accessor, Index, Root};

/// A document being assembled and its one binary buffer.
pub struct Builder {
    pub root: Root,
    pub bin: Vec<u8>,
}

/// Element type of an accessor and its byte encoding.
pub trait Component: Copy {
    const TYPE: ComponentType;
    fn put(self, out: &mut Vec<u8>);
}

impl Component for f32 {
    const TYPE: ComponentType = ComponentType::F32;
    fn put(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}

impl Component for u16 {
    const TYPE: ComponentType = ComponentType::U16;
    fn put(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}

/// What an accessor's elements are: `N` components each, read as `kind`.
pub struct Layout {
    pub kind: Type,
    /// `Some` for vertex attributes and indices (the GPU binding), `None` for animation and
    /// skin data.
    pub target: Option<json::buffer::Target>,
    /// Per-component bounds, written when the spec requires them (POSITION, animation input).
    pub bounds: bool,
}

impl Builder {
    pub fn new(generator: &str) -> Builder {
        let mut root = Root::default();
        root.asset.generator = Some(generator.to_string());
        Builder { root, bin: Vec::new() }
    }

    /// Appends `elements` (each `N` components) as one buffer view and an accessor over it.
    pub fn accessor<T: Component + Into<f64>, const N: usize>(
        &mut self,
        elements: &[[T; N]],
        layout: Layout,
    ) -> Index<Accessor> {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        for element in elements {
            for &c in element {
                c.put(&mut self.bin);
            }
        }
        let view = self.root.push(json::buffer::View {
            buffer: Index::new(0),
            byte_length: USize64::from(self.bin.len() - offset),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: layout.target.map(Valid),
            extensions: None,
            extras: Default::default(),
        });
        let (min, max) = if layout.bounds { bounds(elements) } else { (None, None) };
        self.root.push(Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(elements.len()),
            component_type: Valid(GenericComponentType(T::TYPE)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(layout.kind),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    /// The finished GLB: the one buffer declared, JSON and binary chunks packed.
    pub fn finish(mut self) -> crate::Result<Vec<u8>> {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        self.root.push(json::Buffer {
            byte_length: USize64::from(self.bin.len()),
            name: None,
            uri: None,
            extensions: None,
            extras: Default::default(),
        });
        let text = json::serialize::to_vec(&self.root)
            .map_err(|e| crate::Error::Data(format!("glTF JSON: {e}")))?;
        let glb = gltf::binary::Glb {
            header: gltf::binary::Header { magic: *b"glTF", version: 2, length: 0 },
            json: std::borrow::Cow::Owned(text),
            bin: Some(std::borrow::Cow::Owned(self.bin)),
        };
        glb.to_vec().map_err(|e| crate::Error::Data(format!("GLB container: {e}")))
    }
}

fn bounds<T: Copy + Into<f64>, const N: usize>(
    elements: &[[T; N]],
) -> (Option<json::Value>, Option<json::Value>) {
    let mut lo = [f64::INFINITY; N];
    let mut hi = [f64::NEG_INFINITY; N];
    for element in elements {
        for (k, &c) in element.iter().enumerate() {
            lo[k] = lo[k].min(c.into());
            hi[k] = hi[k].max(c.into());
        }
    }
    (Some(json::Value::from(lo.to_vec())), Some(json::Value::from(hi.to_vec())))
}
