//! The bytes of an export file: the prepared motion in the format the options chose.

use super::{Format, Prepared};
use crate::{bvh, glb, Result};

/// BVH text (UTF-8) or GLB bytes of `prepared`. The GLB's animation ends on the closing frame
/// so that it lasts `frames` / fps and loops without a seam; the BVH loops by itself.
///
/// # Errors
/// The GLB writer's (`glb::write`): a motion it cannot write.
pub fn encode(prepared: &Prepared) -> Result<Vec<u8>> {
    match prepared.options.format {
        Format::Bvh => Ok(bvh::write(&prepared.motion).into_bytes()),
        Format::Glb => {
            let mut motion = prepared.motion.clone();
            motion.frames.push(prepared.closing.clone());
            glb::write(&motion, &prepared.motion.source)
        }
    }
}
