//! Training checkpoints as bytes: everything needed to continue a run exactly where it stopped
//! (the networks with their parameter ids, Adam's state, the replay buffer, the random
//! generators' positions and the episode count). Tensors are encoded as safetensors, the rest is
//! the typed [`super::trainer::TrainerState`]; `train::files` puts them in files.

use std::collections::HashMap;

use safetensors::tensor::{Dtype, SafeTensors, TensorView};

/// One parameter tensor in a checkpoint.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredParam {
    pub name: String,
    pub id: u64,
    pub shape: Vec<usize>,
    pub values: Vec<f32>,
}

/// Why a part of a checkpoint could not be encoded or decoded.
#[derive(Debug, thiserror::Error)]
#[error("{part}: {message}")]
pub struct CheckpointError {
    /// The part: a file name of the checkpoint (`networks.safetensors`, `trainer.json`, …).
    pub part: &'static str,
    pub message: String,
}

impl CheckpointError {
    pub fn new(part: &'static str, message: impl ToString) -> Self {
        Self {
            part,
            message: message.to_string(),
        }
    }
}

/// Named arrays as read back: name → (shape, values).
pub type Arrays = HashMap<String, (Vec<usize>, Vec<f32>)>;

/// Named f32 arrays (with their shapes) and string metadata as safetensors bytes: the one
/// encoder of this module, the policy files and the checkpoints.
pub fn encode_arrays(
    arrays: &[(String, Vec<usize>, &[f32])],
    metadata: Option<HashMap<String, String>>,
) -> Result<Vec<u8>, String> {
    let bytes: Vec<Vec<u8>> = arrays
        .iter()
        .map(|(_, _, v)| v.iter().flat_map(|x| x.to_le_bytes()).collect())
        .collect();
    let views = arrays
        .iter()
        .zip(&bytes)
        .map(|((name, shape, _), data)| TensorView::new(Dtype::F32, shape.clone(), data).map(|v| (name.clone(), v)))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    safetensors::serialize(views, metadata).map_err(|e| e.to_string())
}

/// Every f32 array of safetensors bytes, and the metadata.
pub fn decode_arrays(bytes: &[u8]) -> Result<(Arrays, HashMap<String, String>), String> {
    let (_, header) = SafeTensors::read_metadata(bytes).map_err(|e| e.to_string())?;
    let metadata = header.metadata().clone().unwrap_or_default();
    let tensors = SafeTensors::deserialize(bytes).map_err(|e| e.to_string())?;
    let mut out = HashMap::new();
    for (name, view) in tensors.tensors() {
        if view.dtype() != Dtype::F32 {
            return Err(format!("`{name}` is {:?}, expected F32", view.dtype()));
        }
        let values = view
            .data()
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        out.insert(name, (view.shape().to_vec(), values));
    }
    Ok((out, metadata))
}

/// Network parameters as safetensors bytes, their ids in the metadata.
pub fn encode_params(params: &[StoredParam]) -> Result<Vec<u8>, String> {
    let arrays: Vec<(String, Vec<usize>, &[f32])> = params
        .iter()
        .map(|p| (p.name.clone(), p.shape.clone(), p.values.as_slice()))
        .collect();
    let ids = params.iter().map(|p| (p.name.clone(), p.id.to_string())).collect();
    encode_arrays(&arrays, Some(ids))
}

/// Reads what [`encode_params`] wrote.
pub fn decode_params(bytes: &[u8]) -> Result<Vec<StoredParam>, String> {
    let (arrays, ids) = decode_arrays(bytes)?;
    arrays
        .into_iter()
        .map(|(name, (shape, values))| {
            let id = ids
                .get(&name)
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| format!("no parameter id for `{name}`"))?;
            Ok(StoredParam {
                name,
                id,
                shape,
                values,
            })
        })
        .collect()
}
