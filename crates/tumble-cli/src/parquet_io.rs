//! Parquet in and out for the batch commands (`analyze-many`, `survey`): list columns of points
//! read into the flat columns of [`tumble::batch::Objects`], and the library's result columns
//! written as Arrow arrays. A file is written beside its destination and renamed onto it only
//! when complete: a run writes the whole file or none.

use std::fs::{self, File};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use arrow_array::{
    Array, ArrayRef, BooleanArray, Float64Array, GenericListArray, Int64Array, OffsetSizeTrait,
    RecordBatch, StringArray, UInt64Array,
};
use arrow_schema::DataType;
use parquet::arrow::ArrowWriter;
use parquet::basic::Compression;
use parquet::file::properties::WriterProperties;
use tumble::batch::Column;

/// The flat columns of one batch of objects, and the objects that cannot be analysed (a null
/// list or value, columns of different lengths), with why.
pub struct FlatBatch {
    pub offsets: Vec<usize>,
    pub t_days: Vec<f64>,
    pub mag: Vec<f64>,
    pub mag_err: Option<Vec<f64>>,
    pub block: Option<Vec<i64>>,
    pub bad: Vec<(usize, String)>,
}

/// The values of object `k` of a list column of `f64` (`None`: a null list or a null value).
fn f64_list<O: OffsetSizeTrait>(a: &GenericListArray<O>, k: usize) -> Option<Vec<f64>> {
    if a.is_null(k) {
        return None;
    }
    let v = a.value(k);
    let v = v.as_any().downcast_ref::<Float64Array>()?;
    (v.null_count() == 0).then(|| v.values().to_vec())
}

fn i64_list<O: OffsetSizeTrait>(a: &GenericListArray<O>, k: usize) -> Option<Vec<i64>> {
    if a.is_null(k) {
        return None;
    }
    let v = a.value(k);
    let v = v.as_any().downcast_ref::<Int64Array>()?;
    (v.null_count() == 0).then(|| v.values().to_vec())
}

/// A list column of the batch, as a function from object to its values.
type ListGetter<'a> = Box<dyn Fn(usize) -> Option<Want> + 'a>;

fn list_column<'a>(
    batch: &'a RecordBatch,
    name: &str,
    file: &str,
    want: DataType,
) -> Result<Option<ListGetter<'a>>> {
    let Some(col) = batch.column_by_name(name) else {
        return Ok(None);
    };
    let inner_ok = |dt: &DataType| *dt == want;
    let getter: ListGetter<'a> = match col.data_type() {
        DataType::List(f) if inner_ok(f.data_type()) => {
            let a = col
                .as_any()
                .downcast_ref::<GenericListArray<i32>>()
                .context("list column")?;
            Box::new(move |k| get::<i32>(a, k, &want))
        }
        DataType::LargeList(f) if inner_ok(f.data_type()) => {
            let a = col
                .as_any()
                .downcast_ref::<GenericListArray<i64>>()
                .context("large list column")?;
            Box::new(move |k| get::<i64>(a, k, &want))
        }
        other => bail!(
            "{file}: column {name} must be a list of {want} (one list per object), found {other}"
        ),
    };
    Ok(Some(getter))
}

/// Either kind of list values.
pub enum Want {
    F64(Vec<f64>),
    I64(Vec<i64>),
}

fn get<O: OffsetSizeTrait>(a: &GenericListArray<O>, k: usize, want: &DataType) -> Option<Want> {
    if *want == DataType::Int64 {
        i64_list(a, k).map(Want::I64)
    } else {
        f64_list(a, k).map(Want::F64)
    }
}

fn f64s(w: Option<Want>) -> Option<Vec<f64>> {
    match w {
        Some(Want::F64(v)) => Some(v),
        _ => None,
    }
}

fn i64s(w: Option<Want>) -> Option<Vec<i64>> {
    match w {
        Some(Want::I64(v)) => Some(v),
        _ => None,
    }
}

/// The objects of one record batch: list columns `t`, `mag`, optional `err` (list of double) and
/// optional `block` (list of int64).
pub fn flatten(batch: &RecordBatch, file: &str) -> Result<FlatBatch> {
    let need = |name: &str| -> Result<ListGetter<'_>> {
        list_column(batch, name, file, DataType::Float64)?.with_context(|| {
            format!("{file}: no column {name} (list columns t, mag, optional err and block)")
        })
    };
    let t = need("t")?;
    let mag = need("mag")?;
    let err = list_column(batch, "err", file, DataType::Float64)?;
    let block = list_column(batch, "block", file, DataType::Int64)?;
    let mut out = FlatBatch {
        offsets: vec![0],
        t_days: Vec::new(),
        mag: Vec::new(),
        mag_err: err.as_ref().map(|_| Vec::new()),
        block: block.as_ref().map(|_| Vec::new()),
        bad: Vec::new(),
    };
    for k in 0..batch.num_rows() {
        let tk = f64s(t(k));
        let mk = f64s(mag(k));
        let ek = err.as_ref().map(|g| f64s(g(k)));
        let bk = block.as_ref().map(|g| i64s(g(k)));
        let problem = match (&tk, &mk) {
            (None, _) => Some("t is null or holds a null".to_string()),
            (_, None) => Some("mag is null or holds a null".to_string()),
            (Some(t), Some(m)) if t.len() != m.len() => {
                Some(format!("t has {} points but mag has {}", t.len(), m.len()))
            }
            (Some(t), _) => match (&ek, &bk) {
                (Some(None), _) => Some("err is null or holds a null".to_string()),
                (Some(Some(e)), _) if e.len() != t.len() => {
                    Some(format!("t has {} points but err has {}", t.len(), e.len()))
                }
                (_, Some(None)) => Some("block is null or holds a null".to_string()),
                (_, Some(Some(b))) if b.len() != t.len() => Some(format!(
                    "t has {} points but block has {}",
                    t.len(),
                    b.len()
                )),
                _ => None,
            },
        };
        match problem {
            Some(p) => out.bad.push((k, p)),
            None => {
                out.t_days.extend(tk.into_iter().flatten());
                out.mag.extend(mk.into_iter().flatten());
                if let (Some(dst), Some(Some(e))) = (out.mag_err.as_mut(), ek) {
                    dst.extend(e);
                }
                if let (Some(dst), Some(Some(b))) = (out.block.as_mut(), bk) {
                    dst.extend(b);
                }
            }
        }
        out.offsets.push(out.t_days.len());
    }
    Ok(out)
}

/// A library column as an Arrow array.
pub fn arrow_column(c: Column) -> ArrayRef {
    match c {
        Column::U64(v) => Arc::new(UInt64Array::from(v)),
        Column::Bool(v) => Arc::new(BooleanArray::from(v)),
        Column::F64(v) => Arc::new(Float64Array::from(v)),
        Column::Str(v) => Arc::new(StringArray::from(v)),
    }
}

/// A Parquet file written beside its destination and moved onto it by [`ParquetOut::commit`];
/// dropped uncommitted, the partial file is removed.
pub struct ParquetOut {
    dest: PathBuf,
    part: PathBuf,
    writer: Option<ArrowWriter<File>>,
}

impl ParquetOut {
    /// Check the destination before any work: not a folder, its folder exists.
    pub fn check(dest: &Path) -> Result<()> {
        if dest.is_dir() {
            bail!("--out {} is a folder; give a file name", dest.display());
        }
        let parent = dest.parent().filter(|p| !p.as_os_str().is_empty());
        if let Some(p) = parent
            && !p.is_dir()
        {
            bail!(
                "--out {}: folder {} does not exist",
                dest.display(),
                p.display()
            );
        }
        Ok(())
    }

    /// Open the partial file for batches of `schema`.
    pub fn create(dest: &Path, schema: arrow_schema::SchemaRef) -> Result<ParquetOut> {
        Self::check(dest)?;
        let name = dest
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out.parquet".into());
        let part = dest.with_file_name(format!(".{name}.tumble-{}", std::process::id()));
        let file =
            File::create(&part).with_context(|| format!("cannot create {}", part.display()))?;
        let props = WriterProperties::builder()
            .set_compression(Compression::SNAPPY)
            .build();
        let writer = ArrowWriter::try_new(file, schema, Some(props))?;
        Ok(ParquetOut {
            dest: dest.to_path_buf(),
            part,
            writer: Some(writer),
        })
    }

    /// Write one batch as one row group.
    pub fn write(&mut self, batch: &RecordBatch) -> Result<()> {
        let w = self.writer.as_mut().context("writer closed")?;
        w.write(batch)?;
        w.flush()?;
        Ok(())
    }

    /// Finish the file and move it onto the destination.
    pub fn commit(mut self) -> Result<()> {
        if let Some(w) = self.writer.take() {
            w.close()?;
        }
        if let Err(e) = fs::rename(&self.part, &self.dest) {
            let _ = fs::remove_file(&self.part);
            return Err(e)
                .with_context(|| format!("cannot move the output onto {}", self.dest.display()));
        }
        Ok(())
    }
}

impl Drop for ParquetOut {
    fn drop(&mut self) {
        if self.writer.is_some() {
            self.writer = None;
            let _ = fs::remove_file(&self.part);
        }
    }
}
