//! Figures for print: the SVG's `p_d`, `q̇_d`, `J_n` written with real subscripts, and a PDF
//! (vector, 7 in wide) and a PNG (raster, 2× the SVG's pixels) beside each SVG, in pure Rust
//! (`svg2pdf` and `resvg` over one parse by `usvg`, with the system's fonts).

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use resvg::{tiny_skia, usvg};

use super::figures::{FigureError, PX_PER_INCH};

/// Pixels of the PNG per pixel of the SVG: 1440 px for a 720 px figure, 206 dpi at 7 in.
const PNG_SCALE: f32 = 2.0;

/// Rewrites the SVG at `path` so that `x_y` in its text (`p_d`, `J_n`, `q̇_d`) is x with a
/// subscript y, as a paper prints it: plotters writes text as it is given.
pub fn subscripts_in(path: &Path) -> Result<(), FigureError> {
    let fail = |message: String| FigureError::Draw {
        path: path.display().to_string(),
        message,
    };
    let svg = std::fs::read_to_string(path).map_err(|e| fail(format!("cannot read it back: {e}")))?;
    std::fs::write(path, subscripts(&svg)).map_err(|e| fail(format!("cannot rewrite it: {e}")))
}

/// `svg` with every `x_y` inside a text element's content (never inside a tag) turned into x
/// followed by y in a subscript `tspan`: y is the run of letters and digits after the `_`, x any
/// letter (with its combining marks, as in q̇).
pub fn subscripts(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len() + svg.len() / 16);
    let mut in_tag = false;
    let mut chars = svg.chars().peekable();
    let mut previous_is_letter = false;
    while let Some(c) = chars.next() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            '_' if !in_tag && previous_is_letter && chars.peek().is_some_and(|n| n.is_alphanumeric()) => {
                out.push_str(r#"<tspan baseline-shift="sub" font-size="75%">"#);
                while let Some(&n) = chars.peek().filter(|n| n.is_alphanumeric()) {
                    out.push(n);
                    chars.next();
                }
                out.push_str("</tspan>");
                previous_is_letter = false;
                continue;
            }
            _ => {}
        }
        // A combining mark (the dot of q̇) keeps its letter's standing.
        let combining = ('\u{300}'..='\u{36f}').contains(&c);
        previous_is_letter = if combining {
            previous_is_letter
        } else {
            c.is_alphabetic()
        };
        out.push(c);
    }
    out
}

/// Sans-serif families the figures' text (`sans-serif`) is set in, the first one installed;
/// fontdb's own default, Arial, is seldom on Linux, and text without a face is dropped.
const SANS_SERIF: [&str; 6] = [
    "DejaVu Sans",
    "Liberation Sans",
    "Noto Sans",
    "FreeSans",
    "Arial",
    "Helvetica",
];

/// The system's fonts, loaded once, with `sans-serif` set to one of them.
fn fonts() -> Arc<usvg::fontdb::Database> {
    static FONTS: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = usvg::fontdb::Database::new();
            db.load_system_fonts();
            let installed: Vec<String> = db
                .faces()
                .flat_map(|face| face.families.iter().map(|(name, _)| name.clone()))
                .collect();
            let family = SANS_SERIF
                .iter()
                .find(|f| installed.iter().any(|i| i == *f))
                .map(|f| f.to_string())
                .or_else(|| installed.first().cloned());
            if let Some(family) = family {
                db.set_sans_serif_family(family);
            }
            Arc::new(db)
        })
        .clone()
}

/// Why no PDF or PNG was made of a figure.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error(
        "no font on this machine to set the figures' text in: the PDF and PNG copies are left out (install one, e.g. `apt-get install fonts-dejavu-core`); the SVGs are complete"
    )]
    NoFonts,
    #[error("{}: {message}", path.display())]
    Convert { path: PathBuf, message: String },
}

/// Writes `name.pdf` and `name.png` beside the figure `name.svg` at `svg`; returns their paths.
pub fn print_copies(svg: &Path) -> Result<[PathBuf; 2], ExportError> {
    let fonts = fonts();
    if fonts.is_empty() {
        return Err(ExportError::NoFonts);
    }
    let fail = |message: String| ExportError::Convert {
        path: svg.to_owned(),
        message,
    };
    let text = std::fs::read(svg).map_err(|e| fail(format!("cannot read it: {e}")))?;
    let options = usvg::Options {
        fontdb: fonts,
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_data(&text, &options).map_err(|e| fail(format!("not an SVG usvg reads: {e}")))?;
    let pdf_path = svg.with_extension("pdf");
    let pdf = svg2pdf::to_pdf(
        &tree,
        svg2pdf::ConversionOptions::default(),
        svg2pdf::PageOptions { dpi: PX_PER_INCH },
    )
    .map_err(|e| fail(format!("PDF: {e}")))?;
    std::fs::write(&pdf_path, pdf).map_err(|e| fail(format!("cannot write {}: {e}", pdf_path.display())))?;
    let png_path = svg.with_extension("png");
    let size = tree
        .size()
        .to_int_size()
        .scale_by(PNG_SCALE)
        .ok_or_else(|| fail("empty figure".to_owned()))?;
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| fail("figure too large to raster".to_owned()))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(PNG_SCALE, PNG_SCALE),
        &mut pixmap.as_mut(),
    );
    pixmap
        .save_png(&png_path)
        .map_err(|e| fail(format!("cannot write {}: {e}", png_path.display())))?;
    Ok([pdf_path, png_path])
}
