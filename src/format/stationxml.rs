//! FDSN StationXML (1.1 and 1.2): the channel epochs and their response
//! stages. Only what evaluating a response needs is kept.

use crate::time::parse_time_ns;
use std::path::Path;

use rustfft::num_complex::Complex64;

use crate::error::{Error, IoContext, Result};

/// One channel epoch: codes, validity and response.
#[derive(Debug, Clone)]
pub struct ChannelEpoch {
    pub network: String,
    pub station: String,
    pub location: String,
    pub channel: String,
    pub start_ns: Option<i64>,
    pub end_ns: Option<i64>,
    pub response: Option<Response>,
    /// Line of the `<Channel>` element, for messages.
    pub line: u32,
}

#[derive(Debug, Clone)]
pub struct Response {
    /// Units the first stage (else the overall sensitivity) takes in.
    pub input_units: String,
    pub sensitivity: Option<f64>,
    /// The frequency the overall sensitivity is given at.
    pub sensitivity_freq: Option<f64>,
    pub stages: Vec<Stage>,
}

#[derive(Debug, Clone)]
pub struct Stage {
    pub number: u32,
    pub filter: Filter,
    pub gain: Option<f64>,
    /// The frequency the stage gain is given at (`StageGain/Frequency`).
    pub gain_freq: Option<f64>,
    /// The rate into this stage (its decimation's input), for digital filters.
    pub input_rate: Option<f64>,
}

#[derive(Debug, Clone)]
pub enum Filter {
    /// `s = i*2*pi*f` (Laplace, rad/s), `s = i*f` (Laplace, Hz) or
    /// `z = exp(i*2*pi*f/rate)` (digital).
    PolesZeros {
        kind: PzKind,
        a0: f64,
        /// The frequency `a0` normalises the poles and zeros at.
        a0_freq: Option<f64>,
        zeros: Vec<Complex64>,
        poles: Vec<Complex64>,
    },
    /// A rational transfer function of coefficients (FIR when no
    /// denominator); `analog` ones are polynomials in s = i*2*pi*f.
    Coefficients {
        analog: Option<PzKind>,
        /// A FIR given by half its coefficients (`Symmetry` EVEN or ODD),
        /// expanded here: evalresp checks only asymmetric FIRs' sums.
        symmetric: bool,
        numerator: Vec<f64>,
        denominator: Vec<f64>,
    },
    /// A gain-only stage.
    None,
    /// What this evaluator does not handle (ResponseList, Polynomial).
    Unsupported(String),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PzKind {
    LaplaceRadians,
    LaplaceHertz,
    Digital,
}

fn child<'a>(n: roxmltree::Node<'a, 'a>, name: &str) -> Option<roxmltree::Node<'a, 'a>> {
    n.children().find(|c| c.tag_name().name() == name)
}

fn children<'a>(
    n: roxmltree::Node<'a, 'a>,
    name: &'a str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'a>> + 'a {
    n.children().filter(move |c| c.tag_name().name() == name)
}

fn number(n: Option<roxmltree::Node>) -> Option<f64> {
    n.and_then(|n| n.text()).and_then(|t| t.trim().parse().ok())
}

fn units(n: roxmltree::Node) -> Option<String> {
    child(n, "InputUnits")
        .and_then(|u| child(u, "Name"))
        .and_then(|x| x.text())
        .map(|t| t.trim().to_string())
}

/// Reads every channel epoch of a StationXML file.
pub fn read(path: &Path) -> Result<Vec<ChannelEpoch>> {
    let text = std::fs::read_to_string(path).at(path)?;
    parse(&text, path)
}

/// The deepest nesting of elements taken: StationXML's is about a dozen
/// (FDSNStationXML, Network, Station, Channel, Response, Stage, ...), and
/// a parser and the code that walks its tree should not meet 20,000.
pub const MAX_DEPTH: usize = 256;

/// The line where the elements of `text` first nest deeper than
/// [`MAX_DEPTH`], if they do: a count of open and closed tags that skips
/// comments, declarations and processing instructions, good enough to
/// bound what a real parser is then given.
fn too_deep(text: &str) -> Option<usize> {
    let b = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while let Some(at) = b[i..].iter().position(|&c| c == b'<') {
        let start = i + at;
        let end = match b[start..].iter().position(|&c| c == b'>') {
            Some(e) => start + e,
            None => return None,
        };
        let tag = &b[start + 1..end];
        match tag.first() {
            Some(b'/') => depth = depth.saturating_sub(1),
            Some(b'?' | b'!') => {}
            _ if tag.last() == Some(&b'/') => {}
            _ => {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Some(1 + b[..start].iter().filter(|&&c| c == b'\n').count());
                }
            }
        }
        i = end + 1;
    }
    None
}

/// Parses StationXML text (`path` names it in errors).
pub fn parse(text: &str, path: &Path) -> Result<Vec<ChannelEpoch>> {
    if let Some(line) = too_deep(text) {
        return Err(Error::Invalid(format!(
            "{}: line {line}: elements nested more than {MAX_DEPTH} deep; StationXML nests a dozen, so this is no inventory: give an FDSN StationXML file",
            path.display()
        )));
    }
    let doc = roxmltree::Document::parse(text).map_err(|e| {
        Error::Invalid(format!(
            "{}: not valid XML ({e}); give an FDSN StationXML file",
            path.display()
        ))
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "FDSNStationXML" {
        return Err(Error::Invalid(format!(
            "{}: the root element is <{}>, not <FDSNStationXML>; give an FDSN StationXML file (e.g. from an FDSN station service or ObsPy's inventory.write(..., format=\"STATIONXML\"))",
            path.display(),
            root.tag_name().name()
        )));
    }
    let mut out = Vec::new();
    for net in children(root, "Network") {
        for sta in children(net, "Station") {
            for cha in children(sta, "Channel") {
                let attr =
                    |n: roxmltree::Node, a: &str| n.attribute(a).unwrap_or("").trim().to_string();
                out.push(ChannelEpoch {
                    network: attr(net, "code"),
                    station: attr(sta, "code"),
                    location: attr(cha, "locationCode").trim_matches('-').to_string(),
                    channel: attr(cha, "code"),
                    start_ns: cha.attribute("startDate").and_then(parse_time_ns),
                    end_ns: cha.attribute("endDate").and_then(parse_time_ns),
                    response: child(cha, "Response").map(response),
                    line: doc.text_pos_at(cha.range().start).row,
                });
            }
        }
    }
    Ok(out)
}

fn response(r: roxmltree::Node) -> Response {
    let sens = child(r, "InstrumentSensitivity");
    let mut stages: Vec<Stage> = children(r, "Stage").map(stage).collect();
    stages.sort_by_key(|s| s.number);
    let first_units = children(r, "Stage")
        .filter_map(|s| {
            s.children()
                .find_map(|f| units(f).filter(|_| f.is_element()))
        })
        .next();
    Response {
        input_units: first_units
            .or_else(|| sens.and_then(units))
            .unwrap_or_default(),
        sensitivity: number(sens.and_then(|s| child(s, "Value"))),
        sensitivity_freq: number(sens.and_then(|s| child(s, "Frequency"))),
        stages,
    }
}

fn complex_list(n: roxmltree::Node, name: &str) -> Vec<Complex64> {
    children(n, name)
        .map(|p| {
            Complex64::new(
                number(child(p, "Real")).unwrap_or(0.0),
                number(child(p, "Imaginary")).unwrap_or(0.0),
            )
        })
        .collect()
}

fn pz_kind(s: &str) -> PzKind {
    let s = s.to_ascii_uppercase();
    if s.contains("HERTZ") {
        PzKind::LaplaceHertz
    } else if s.contains("DIGITAL") {
        PzKind::Digital
    } else {
        PzKind::LaplaceRadians
    }
}

fn stage(s: roxmltree::Node) -> Stage {
    let stage_number = s
        .attribute("number")
        .and_then(|n| n.trim().parse().ok())
        .unwrap_or(0);
    let gain = number_of(s, "StageGain");
    let input_rate = child(s, "Decimation").and_then(|d| number(child(d, "InputSampleRate")));
    let filter = if let Some(pz) = child(s, "PolesZeros") {
        Filter::PolesZeros {
            kind: pz_kind(
                child(pz, "PzTransferFunctionType")
                    .and_then(|t| t.text())
                    .unwrap_or(""),
            ),
            a0: number(child(pz, "NormalizationFactor")).unwrap_or(1.0),
            a0_freq: number(child(pz, "NormalizationFrequency")),
            zeros: complex_list(pz, "Zero"),
            poles: complex_list(pz, "Pole"),
        }
    } else if let Some(c) = child(s, "Coefficients") {
        let kind = child(c, "CfTransferFunctionType")
            .and_then(|t| t.text())
            .unwrap_or("DIGITAL");
        let values = |name| children(c, name).filter_map(|n| number(Some(n))).collect();
        Filter::Coefficients {
            analog: (!kind.to_ascii_uppercase().contains("DIGITAL")).then(|| pz_kind(kind)),
            symmetric: false,
            numerator: values("Numerator"),
            denominator: values("Denominator"),
        }
    } else if let Some(f) = child(s, "FIR") {
        let c: Vec<f64> = children(f, "NumeratorCoefficient")
            .filter_map(|n| number(Some(n)))
            .collect();
        let symmetry = child(f, "Symmetry")
            .and_then(|t| t.text())
            .unwrap_or("NONE")
            .trim()
            .to_ascii_uppercase();
        fir(
            c,
            match symmetry.as_str() {
                "EVEN" => Some(true),
                "ODD" => Some(false),
                _ => None,
            },
        )
    } else if child(s, "ResponseList").is_some() {
        Filter::Unsupported("a ResponseList stage".into())
    } else if child(s, "Polynomial").is_some() {
        Filter::Unsupported("a Polynomial stage (a non-linear sensor)".into())
    } else {
        Filter::None
    };
    Stage {
        number: stage_number,
        filter,
        gain,
        gain_freq: child(s, "StageGain").and_then(|g| number(child(g, "Frequency"))),
        input_rate,
    }
}

/// A FIR filter from its coefficients as given: all of them (`even`
/// None), or the first half of a symmetric one, with (`Some(false)`, odd
/// length) or without (`Some(true)`) a centre to mirror about.
pub(crate) fn fir(c: Vec<f64>, even: Option<bool>) -> Filter {
    let numerator = match even {
        Some(true) => c.iter().chain(c.iter().rev()).copied().collect(),
        Some(false) if !c.is_empty() => c
            .iter()
            .chain(c[..c.len() - 1].iter().rev())
            .copied()
            .collect(),
        _ => c,
    };
    Filter::Coefficients {
        analog: None,
        symmetric: even.is_some(),
        numerator,
        denominator: Vec::new(),
    }
}

fn number_of(s: roxmltree::Node, name: &str) -> Option<f64> {
    child(s, name).and_then(|g| number(child(g, "Value")))
}

/// One channel of a flat response: counts per unit at every frequency.
pub struct FlatChannel {
    pub id: crate::format::mseed::SeedId,
    pub sample_rate_hz: f64,
    pub counts_per_unit: f64,
    /// StationXML's name of the unit (`M/S**2`, `M/S`, `M`, `PA`).
    pub unit: &'static str,
}

/// The StationXML name of a config unit with a physical meaning, if any
/// (counts and volts have none to remove).
pub fn unit_name(unit: &str) -> Option<&'static str> {
    match unit {
        "m/s^2" => Some("M/S**2"),
        "m/s" => Some("M/S"),
        "m" => Some("M"),
        "Pa" => Some("PA"),
        _ => None,
    }
}

/// An FDSN StationXML 1.2 inventory of `channels`, each with a flat
/// response (an overall sensitivity alone, at 1 Hz), open from 1970: what
/// `huddle export` writes beside the archive, so that its replay (or
/// ObsPy) has the boards' physical units.
pub fn flat_inventory(channels: &[FlatChannel]) -> String {
    use std::fmt::Write;
    let esc = |t: &str| {
        t.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('"', "&quot;")
    };
    let mut out = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<FDSNStationXML xmlns=\"http://www.fdsn.org/xml/station/1\" schemaVersion=\"1.2\">\n  <Source>huddle export</Source>\n  <Created>1970-01-01T00:00:00Z</Created>\n",
    );
    let mut networks: Vec<&str> = Vec::new();
    for c in channels {
        if !networks.contains(&c.id.network.as_str()) {
            networks.push(&c.id.network);
        }
    }
    for net in networks {
        let _ = writeln!(out, "  <Network code=\"{}\">", esc(net));
        let mut stations: Vec<&str> = Vec::new();
        for c in channels.iter().filter(|c| c.id.network == net) {
            if !stations.contains(&c.id.station.as_str()) {
                stations.push(&c.id.station);
            }
        }
        for sta in stations {
            let _ = writeln!(
                out,
                "    <Station code=\"{}\" startDate=\"1970-01-01T00:00:00Z\">\n      <Latitude>0</Latitude>\n      <Longitude>0</Longitude>\n      <Elevation>0</Elevation>\n      <Site><Name>huddle</Name></Site>",
                esc(sta)
            );
            for c in channels
                .iter()
                .filter(|c| c.id.network == net && c.id.station == sta)
            {
                let _ = writeln!(
                    out,
                    "      <Channel code=\"{}\" locationCode=\"{}\" startDate=\"1970-01-01T00:00:00Z\">\n        <Latitude>0</Latitude>\n        <Longitude>0</Longitude>\n        <Elevation>0</Elevation>\n        <Depth>0</Depth>\n        <SampleRate>{}</SampleRate>\n        <Response>\n          <InstrumentSensitivity>\n            <Value>{:e}</Value>\n            <Frequency>1.0</Frequency>\n            <InputUnits><Name>{}</Name></InputUnits>\n            <OutputUnits><Name>COUNTS</Name></OutputUnits>\n          </InstrumentSensitivity>\n        </Response>\n      </Channel>",
                    esc(&c.id.channel),
                    esc(&c.id.location),
                    c.sample_rate_hz,
                    c.counts_per_unit,
                    c.unit
                );
            }
            out += "    </Station>\n";
        }
        out += "  </Network>\n";
    }
    out += "</FDSNStationXML>\n";
    out
}
