"""Builds the Hand Landmarker model bundles that the console's hand tracker loads with
`@mediapipe/tasks-vision` (issue 41), from the models the legacy `@mediapipe/hands` npm package
ships (Apache-2.0, (c) Google LLC): its palm detectors (packed in
`hands_solution_packed_assets.data`) and its landmark models (`hand_landmark_{lite,full}.tflite`).

Why: the Hand Landmarker task takes a `.task` bundle (a zip holding `hand_detector.tflite` and
`hand_landmarks_detector.tflite`), and its runtime reads each model's input normalisation from the
TFLite metadata ("Input tensor has type float32: it requires specifying NormalizationOptions
metadata"), which the legacy models lack (their graph did the normalisation). This adds that
metadata, nothing else: both models take RGB in [0, 1] (mean 0, std 255 of the 8-bit image), the
tensors and weights are the package's bytes. The bundle Google publishes is downloaded from a CDN,
not shipped by a registry, and nothing here may be fetched at run time.

Needs `tflite-support==0.4.4` (PyPI; its metadata writer). Deterministic: the same package gives
the same bytes (`.ci/run` rebuilds and compares with the committed copy).

    python tools/hand_landmarker_task.py web/node_modules/@mediapipe/hands static/vendor/mediapipe-tasks-vision
"""

import re
import sys
import zipfile
from pathlib import Path

from tensorflow_lite_support.metadata.python.metadata_writers import metadata_info, metadata_writer, writer_utils
from tflite_support import metadata_schema_py_generated as schema

# The legacy package's palm detector and landmark model for each variant the console offers.
VARIANTS = {
    "lite": ("palm_detection_lite.tflite", "hand_landmark_lite.tflite"),
    "full": ("palm_detection_full.tflite", "hand_landmark_full.tflite"),
}
# A fixed time stamp in the zip (its earliest), so that a rebuild gives the same bytes.
ZIP_TIME = (1980, 1, 1, 0, 0, 0)


def packed_files(package: Path) -> dict[str, bytes]:
    """The files in `hands_solution_packed_assets.data`, by base name: the loader script lists
    each one's byte range."""
    loader = (package / "hands_solution_packed_assets_loader.js").read_text()
    data = (package / "hands_solution_packed_assets.data").read_bytes()
    entries = re.findall(r'"filename":\s*"([^"]+)",\s*"start":\s*(\d+),\s*"end":\s*(\d+)', loader)
    if not entries:
        raise SystemExit(f"{package}: no file list in hands_solution_packed_assets_loader.js")
    out = {}
    for name, start, end in entries:
        start, end = int(start), int(end)
        if not 0 <= start <= end <= len(data):
            raise SystemExit(f"{package}: {name} at bytes {start}..{end} is outside the packed data ({len(data)} bytes)")
        out[Path(name).name] = data[start:end]
    return out


def with_metadata(model: bytes, name: str) -> bytes:
    """`model` with TFLite metadata: the image input's normalisation (RGB, [0, 1]) and its outputs
    named in order."""
    input_types = writer_utils.get_input_tensor_types(model)
    if len(input_types) != 1:
        raise SystemExit(f"{name}: {len(input_types)} inputs, one image expected")
    image = metadata_info.InputImageTensorMd(
        name="image",
        norm_mean=[0.0],
        norm_std=[255.0],
        color_space_type=schema.ColorSpaceType.RGB,
        tensor_type=input_types[0],
    )
    outputs = [metadata_info.TensorMd(name=f"output_{k}") for k in range(len(writer_utils.get_output_tensor_types(model)))]
    writer = metadata_writer.MetadataWriter.create_from_metadata_info(
        model,
        general_md=metadata_info.GeneralMd(name=name, description="from @mediapipe/hands, metadata added by tools/hand_landmarker_task.py"),
        input_md=[image],
        output_md=outputs,
    )
    return writer.populate()


def main() -> None:
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    package, out = Path(sys.argv[1]), Path(sys.argv[2])
    packed = packed_files(package)
    out.mkdir(parents=True, exist_ok=True)
    for variant, (palm_file, landmark_file) in VARIANTS.items():
        if palm_file not in packed:
            raise SystemExit(f"{package}: no {palm_file} in the packed assets (has {sorted(packed)})")
        palm = with_metadata(packed[palm_file], "hand_detector")
        landmarks = with_metadata((package / landmark_file).read_bytes(), "hand_landmarks_detector")
        bundle = out / f"hand_landmarker_{variant}.task"
        with zipfile.ZipFile(bundle, "w", zipfile.ZIP_STORED) as z:
            for name, data in (("hand_detector.tflite", palm), ("hand_landmarks_detector.tflite", landmarks)):
                z.writestr(zipfile.ZipInfo(name, date_time=ZIP_TIME), data)
        print(f"{bundle}: {palm_file} + {landmark_file}, {bundle.stat().st_size} bytes")


if __name__ == "__main__":
    main()
