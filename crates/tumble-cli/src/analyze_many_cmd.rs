//! `tumble analyze-many`: the blind analysis of every object of a Parquet table (list columns
//! `t`, `mag`, optional `err` and `block`, and any `id` column passed through), one row of
//! results per object ([`tumble::batch`]), streamed one row group at a time so that memory does
//! not grow with the file; and `tumble survey`, which writes a synthetic survey in that layout.

use std::fs::File;
use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use arrow_array::{ArrayRef, Float64Array, Int64Array, ListArray, RecordBatch, StringArray};
use arrow_schema::{DataType, Field, Schema};
use clap::Args;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use tumble::batch::{self, ObjectRow, Objects, Preset};
use tumble::progress::Progress;

use crate::parquet_io::{FlatBatch, ParquetOut, arrow_column, flatten};
use crate::progress_bar::Bar;

#[derive(Args)]
pub struct AnalyzeManyArgs {
    /// Parquet file: one row per object, list columns t (days), mag, optional err and block
    /// (int64 labels: each block gets a fitted zero point); other columns named by --keep are
    /// copied to the output.
    pub input: PathBuf,
    /// Output Parquet file (written whole or not at all).
    #[arg(long)]
    pub out: PathBuf,
    /// full: the analysis of `tumble analyze`; screen: a cheaper search for surveys; quick: the
    /// survey's first stage, flags and periods without readings.
    #[arg(long, default_value = "full")]
    pub preset: String,
    /// Input columns copied to the output before the results (default: id, if present).
    #[arg(long, value_delimiter = ',')]
    pub keep: Option<Vec<String>>,
}

/// Advances the terminal bar across row groups (the library starts its count per call).
struct Across<'a>(&'a Bar);

impl Progress for Across<'_> {
    fn start(&self, _total: u64) {}
    fn advance(&self, done: u64) {
        self.0.advance(done);
    }
}

pub fn run_analyze_many(args: &AnalyzeManyArgs) -> Result<()> {
    let preset = Preset::from_name(&args.preset)?;
    let opts = preset.options();
    ParquetOut::check(&args.out)?;
    let name = args.input.display().to_string();
    let file = File::open(&args.input).with_context(|| format!("cannot open {name}"))?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file.try_clone()?)
        .with_context(|| format!("{name} is not a Parquet file"))?;
    let in_schema = builder.schema().clone();
    let n_groups = builder.metadata().num_row_groups();
    let n_rows = builder.metadata().file_metadata().num_rows();
    for c in ["t", "mag"] {
        if in_schema.field_with_name(c).is_err() {
            bail!("{name}: no column {c} (list columns t, mag, optional err and block)");
        }
    }
    let keep: Vec<String> = match &args.keep {
        Some(k) => k.clone(),
        None => in_schema
            .field_with_name("id")
            .map(|_| vec!["id".to_string()])
            .unwrap_or_default(),
    };
    let mut fields: Vec<Field> = Vec::new();
    for k in &keep {
        let f = in_schema
            .field_with_name(k)
            .with_context(|| format!("{name}: --keep names column {k}, which it lacks"))?;
        if batch::ROW_COLUMNS.contains(&k.as_str()) {
            bail!("--keep {k}: the output has a result column of that name");
        }
        fields.push(f.clone());
    }
    let empty = batch::row_columns(&[]);
    for (col, c) in &empty {
        let dt = arrow_column(c.clone()).data_type().clone();
        fields.push(Field::new(*col, dt, true));
    }
    let out_schema = Arc::new(Schema::new(fields));
    let mut out = ParquetOut::create(&args.out, out_schema.clone())?;

    let bar = Bar::new("objects");
    bar.start(n_rows.max(0) as u64);
    let (mut objects, mut failed) = (0usize, 0usize);
    for group in 0..n_groups {
        let reader = ParquetRecordBatchReaderBuilder::try_new(file.try_clone()?)?
            .with_row_groups(vec![group])
            .with_batch_size(usize::MAX)
            .build()?;
        for rb in reader {
            let rb = rb.with_context(|| format!("{name}: row group {group}"))?;
            let rows = analyze_batch(&rb, &name, &opts, &Across(&bar))?;
            objects += rows.len();
            failed += rows.iter().filter(|r| r.error.is_some()).count();
            let mut columns: Vec<ArrayRef> = keep
                .iter()
                .map(|k| rb.column_by_name(k).cloned().context("kept column"))
                .collect::<Result<_>>()?;
            columns.extend(
                batch::row_columns(&rows)
                    .into_iter()
                    .map(|(_, c)| arrow_column(c)),
            );
            out.write(&RecordBatch::try_new(out_schema.clone(), columns)?)?;
        }
    }
    bar.finish();
    out.commit()?;
    outln!(
        "analysed {objects} objects ({failed} could not be, see the error column), preset {}; wrote {}",
        preset.name(),
        args.out.display()
    );
    Ok(())
}

/// The rows of one record batch, in its row order.
fn analyze_batch(
    rb: &RecordBatch,
    name: &str,
    opts: &tumble::analysis::AnalysisOptions,
    progress: &dyn Progress,
) -> Result<Vec<ObjectRow>> {
    let FlatBatch {
        offsets,
        t_days,
        mag,
        mag_err,
        block,
        bad,
    } = flatten(rb, name)?;
    let objects = Objects::new(
        &offsets,
        &t_days,
        &mag,
        mag_err.as_deref(),
        block.as_deref(),
    )?;
    let mut rows = batch::analyze_many(&objects, opts, progress)?;
    for (k, why) in bad {
        rows[k] = ObjectRow::failed(0, why);
    }
    Ok(rows)
}

#[derive(Args)]
pub struct SurveyArgs {
    /// Output Parquet file: id, t, mag, err (lists) and the truth (true_mode, true_p_phi_l_days,
    /// true_p_psi_days).
    #[arg(long)]
    pub out: PathBuf,
    /// Objects drawn.
    #[arg(long, default_value_t = 1000)]
    pub objects: usize,
    /// Most points per object.
    #[arg(long, default_value_t = 300)]
    pub points: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Objects per row group.
    #[arg(long, default_value_t = 1000)]
    pub row_group: usize,
}

/// A list column of `f64` from flat values and offsets.
fn list_f64(offsets: &[usize], values: &[f64]) -> Result<ListArray> {
    let item = Arc::new(Field::new("item", DataType::Float64, false));
    let off: Vec<i32> = offsets
        .iter()
        .map(|&o| i32::try_from(o - offsets[0]))
        .collect::<Result<_, _>>()?;
    let vals = Float64Array::from(values[offsets[0]..*offsets.last().unwrap_or(&0)].to_vec());
    Ok(ListArray::try_new(
        item,
        arrow_buffer::OffsetBuffer::new(off.into()),
        Arc::new(vals),
        None,
    )?)
}

pub fn run_survey(args: &SurveyArgs) -> Result<()> {
    if args.objects == 0 || args.points < 20 || args.row_group == 0 {
        bail!("--objects and --row-group must be positive and --points at least 20");
    }
    ParquetOut::check(&args.out)?;
    let item = |dt| Arc::new(Field::new("item", dt, false));
    let schema = Arc::new(Schema::new(vec![
        Field::new("id", DataType::Int64, false),
        Field::new("t", DataType::List(item(DataType::Float64)), false),
        Field::new("mag", DataType::List(item(DataType::Float64)), false),
        Field::new("err", DataType::List(item(DataType::Float64)), false),
        Field::new("true_mode", DataType::Utf8, true),
        Field::new("true_p_phi_l_days", DataType::Float64, false),
        Field::new("true_p_psi_days", DataType::Float64, false),
    ]));
    let mut out = ParquetOut::create(&args.out, schema.clone())?;
    let bar = Bar::new("survey");
    bar.start(args.objects as u64);
    let mut written = 0;
    for first in (0..args.objects).step_by(args.row_group) {
        let n = args.row_group.min(args.objects - first);
        let s = batch::synthetic_survey(n, first, args.points, args.seed, &Across(&bar));
        let truth = &s.truth;
        let columns: Vec<ArrayRef> = vec![
            Arc::new(Int64Array::from(
                truth.iter().map(|t| t.case as i64).collect::<Vec<_>>(),
            )),
            Arc::new(list_f64(&s.offsets, &s.t_days)?),
            Arc::new(list_f64(&s.offsets, &s.mag)?),
            Arc::new(list_f64(&s.offsets, &s.mag_err)?),
            Arc::new(StringArray::from(
                truth
                    .iter()
                    .map(|t| t.mode.map(tumble::dynamics::Mode::name))
                    .collect::<Vec<_>>(),
            )),
            Arc::new(Float64Array::from(
                truth.iter().map(|t| t.p_phi_l_days).collect::<Vec<_>>(),
            )),
            Arc::new(Float64Array::from(
                truth.iter().map(|t| t.p_psi_days).collect::<Vec<_>>(),
            )),
        ];
        written += truth.len();
        out.write(&RecordBatch::try_new(schema.clone(), columns)?)?;
    }
    bar.finish();
    out.commit()?;
    outln!(
        "wrote {} objects (of {} drawn; a draw whose observation fails is skipped) to {}",
        written,
        args.objects,
        args.out.display()
    );
    Ok(())
}
