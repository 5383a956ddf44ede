//! What the host needs from modelDescription.xml, in either standard: the standard, the
//! instantiation token (FMI 2.0's GUID), the model identifier, the default experiment and the
//! variables. FMI 3.0's arrays keep their elements' FMI 2.0 names (the `org.marine_fmus.elements`
//! annotation), so that a run prints the same lines through either standard. A small reader of
//! start tags and their attributes (the file is machine-written, UTF-8, without DTD or CDATA), so
//! that the host needs only std.

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

/// A variable's type, by FMI 2.0's name (FMI 3.0's `Float64`, `Int32`, `Boolean`, `String`);
/// `Other` is any type the host does not read (FMI 3.0's `UInt64`, ...), by its element name.
#[derive(Debug, Clone, PartialEq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    Other(String),
}

impl Type {
    fn of(standard: Standard, tag: &str) -> Type {
        match (standard, tag) {
            (Standard::Fmi2, "Real") | (Standard::Fmi3, "Float64") => Type::Real,
            (Standard::Fmi2, "Integer") | (Standard::Fmi3, "Int32") => Type::Integer,
            (_, "Boolean") => Type::Boolean,
            (_, "String") => Type::String,
            _ => Type::Other(tag.to_string()),
        }
    }
}

/// The variable elements of FMI 3.0 (section 2.4.7); their children are not variables.
const FMI3_TYPES: [&str; 15] = [
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Enumeration",
    "Clock",
];

/// The annotation that names an FMI 3.0 array's elements by their FMI 2.0 names.
const ELEMENTS_ANNOTATION: &str = "org.marine_fmus.elements";

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub causality: String,
    pub variability: String,
    pub ty: Type,
    /// As written: an array's start lists its elements' starts, separated by spaces.
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// An FMI 3.0 array's elements, by their FMI 2.0 names in order; empty for a scalar.
    pub elements: Vec<String>,
}

impl Variable {
    /// How many values the variable holds: 1 for a scalar.
    pub fn len(&self) -> usize {
        self.elements.len().max(1)
    }

    /// The names its values print under: the elements' for an array, its own for a scalar.
    pub fn value_names(&self) -> Vec<&str> {
        if self.elements.is_empty() {
            vec![self.name.as_str()]
        } else {
            self.elements.iter().map(String::as_str).collect()
        }
    }

    /// The start values as numbers, one per value; None without a start or with a non-number.
    pub fn numeric_starts(&self) -> Option<Vec<f64>> {
        let starts: Vec<f64> = self
            .start
            .as_deref()?
            .split_whitespace()
            .map(str::parse)
            .collect::<Result<_, _>>()
            .ok()?;
        (starts.len() == self.len()).then_some(starts)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub standard: Standard,
    /// FMI 2.0's `guid`, FMI 3.0's `instantiationToken`.
    pub token: String,
    pub identifier: String,
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub variables: Vec<Variable>,
}

/// A start tag: its name and its attributes (key, unescaped value) in order.
type Tag = (String, Vec<(String, String)>);

/// The start tags of `xml` in order.
fn tags(xml: &str) -> Result<Vec<Tag>, String> {
    let mut out = Vec::new();
    let mut rest = xml;
    while let Some(open) = rest.find('<') {
        rest = &rest[open + 1..];
        if rest.starts_with("!--") {
            let end = rest.find("-->").ok_or("unterminated comment")?;
            rest = &rest[end + 3..];
            continue;
        }
        let end = tag_end(rest).ok_or("unterminated tag")?;
        let body = &rest[..end];
        rest = &rest[end + 1..];
        if body.starts_with('/') || body.starts_with('?') || body.starts_with('!') {
            continue;
        }
        let body = body.strip_suffix('/').unwrap_or(body);
        let name_end = body.find(|c: char| c.is_whitespace()).unwrap_or(body.len());
        out.push((body[..name_end].to_string(), attributes(&body[name_end..])?));
    }
    Ok(out)
}

/// The position of the '>' that closes a tag, skipping quoted attribute values.
fn tag_end(s: &str) -> Option<usize> {
    let mut quote = None;
    for (i, c) in s.char_indices() {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '>') => return Some(i),
            _ => {}
        }
    }
    None
}

fn attributes(mut s: &str) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    loop {
        s = s.trim_start();
        if s.is_empty() {
            return Ok(out);
        }
        let eq = s.find('=').ok_or_else(|| format!("attribute without value: {s}"))?;
        let key = s[..eq].trim().to_string();
        let after = s[eq + 1..].trim_start();
        let q = after
            .chars()
            .next()
            .filter(|c| *c == '"' || *c == '\'')
            .ok_or("unquoted attribute")?;
        let close = after[1..].find(q).ok_or("unterminated attribute")?;
        out.push((key, unescape(&after[1..1 + close])));
        s = &after[close + 2..];
    }
}

fn unescape(s: &str) -> String {
    s.replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&#10;", "\n")
        .replace("&amp;", "&")
}

fn get<'a>(attrs: &'a [(String, String)], key: &str) -> Option<&'a str> {
    attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
}

fn number(attrs: &[(String, String)], key: &str) -> Result<Option<f64>, String> {
    get(attrs, key)
        .map(|v| v.parse::<f64>().map_err(|e| format!("{key}=\"{v}\": {e}")))
        .transpose()
}

pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    let tags = tags(xml)?;
    let find = |name: &str| tags.iter().find(|(n, _)| n == name).map(|(_, a)| a);
    let root = find("fmiModelDescription").ok_or("no fmiModelDescription")?;
    let standard = match get(root, "fmiVersion") {
        Some("2.0") => Standard::Fmi2,
        Some(v) if v.starts_with("3.") => Standard::Fmi3,
        v => return Err(format!("fmiVersion {v:?}: the host reads 2.0 and 3.x")),
    };
    let cs = find("CoSimulation").ok_or("no CoSimulation element")?;
    let exp = find("DefaultExperiment").ok_or("no DefaultExperiment")?;
    let (variables, token) = match standard {
        Standard::Fmi2 => (fmi2_variables(&tags)?, get(root, "guid").ok_or("no guid")?),
        Standard::Fmi3 => (
            fmi3_variables(&tags)?,
            get(root, "instantiationToken").ok_or("no instantiationToken")?,
        ),
    };
    Ok(ModelDescription {
        standard,
        token: token.to_string(),
        identifier: get(cs, "modelIdentifier").ok_or("no modelIdentifier")?.to_string(),
        start: number(exp, "startTime")?.unwrap_or(0.0),
        stop: number(exp, "stopTime")?.ok_or("no stopTime")?,
        step: number(exp, "stepSize")?.ok_or("no stepSize")?,
        variables,
    })
}

/// A variable from its attributes and its type's (the same element in FMI 3.0).
fn variable(ty: Type, attrs: &[(String, String)], type_attrs: &[(String, String)]) -> Result<Variable, String> {
    let req = |k: &str| {
        get(attrs, k)
            .map(str::to_string)
            .ok_or(format!("a variable without {k}"))
    };
    Ok(Variable {
        name: req("name")?,
        vr: req("valueReference")?
            .parse()
            .map_err(|e| format!("valueReference: {e}"))?,
        causality: get(attrs, "causality").unwrap_or("local").to_string(),
        variability: get(attrs, "variability").unwrap_or("continuous").to_string(),
        ty,
        start: get(type_attrs, "start").map(str::to_string),
        min: number(type_attrs, "min")?,
        max: number(type_attrs, "max")?,
        elements: Vec::new(),
    })
}

/// FMI 2.0: each ScalarVariable and the type element after it.
fn fmi2_variables(tags: &[Tag]) -> Result<Vec<Variable>, String> {
    let mut variables = Vec::new();
    for (i, (name, attrs)) in tags.iter().enumerate() {
        if name != "ScalarVariable" {
            continue;
        }
        let (ty, type_attrs) = tags.get(i + 1).ok_or("ScalarVariable without a type")?;
        variables.push(variable(Type::of(Standard::Fmi2, ty), attrs, type_attrs)?);
    }
    Ok(variables)
}

/// FMI 3.0: the typed elements inside ModelVariables, each with what its children say: a String's
/// `<Start value>`, the `<Dimension start>`s of an array and its elements' names.
fn fmi3_variables(tags: &[Tag]) -> Result<Vec<Variable>, String> {
    let first = tags
        .iter()
        .position(|(n, _)| n == "ModelVariables")
        .ok_or("no ModelVariables")?;
    let end = tags[first..]
        .iter()
        .position(|(n, _)| n == "ModelStructure")
        .map_or(tags.len(), |k| first + k);
    let mut variables: Vec<(Variable, Option<usize>)> = Vec::new();
    let mut in_elements = false;
    for (name, attrs) in &tags[first + 1..end] {
        if FMI3_TYPES.contains(&name.as_str()) {
            let ty = Type::of(Standard::Fmi3, name);
            variables.push((variable(ty, attrs, attrs)?, None));
            in_elements = false;
            continue;
        }
        let (v, size) = variables
            .last_mut()
            .ok_or_else(|| format!("<{name}> before any variable"))?;
        match name.as_str() {
            "Start" => v.start = get(attrs, "value").map(str::to_string),
            "Dimension" => {
                let n: usize = get(attrs, "start")
                    .ok_or_else(|| format!("{}: a <Dimension> without start (a structural parameter)", v.name))?
                    .parse()
                    .map_err(|e| format!("{}: Dimension start: {e}", v.name))?;
                *size = Some(size.unwrap_or(1) * n);
            }
            "Annotation" => in_elements = get(attrs, "type") == Some(ELEMENTS_ANNOTATION),
            "Element" if in_elements => v
                .elements
                .push(get(attrs, "name").ok_or("an Element without name")?.to_string()),
            _ => {}
        }
    }
    variables
        .into_iter()
        .map(|(mut v, size)| {
            match size {
                None if v.elements.is_empty() => {}
                None => return Err(format!("{}: element names without a <Dimension>", v.name)),
                // Without the annotation: the elements by index, as FMI 3.0 tools name them.
                Some(n) if v.elements.is_empty() => v.elements = (0..n).map(|k| format!("{}[{k}]", v.name)).collect(),
                Some(n) if v.elements.len() == n => {}
                Some(n) => {
                    return Err(format!(
                        "{}: {} element names for {n} elements",
                        v.name,
                        v.elements.len()
                    ))
                }
            }
            Ok(v)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{abc}" description="a &quot;&gt;&quot; b">
  <CoSimulation modelIdentifier="m1" canHandleVariableCommunicationStepSize="true"/>
  <!-- a <comment> -->
  <DefaultExperiment startTime="0" stopTime="2.5" stepSize="0.5"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="3" description="a &lt;b&gt; c" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1e3" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="4" description="" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
"#;

    #[test]
    fn reads_what_the_host_needs() {
        let md = parse(XML).unwrap();
        assert_eq!(md.standard, Standard::Fmi2);
        assert_eq!((md.token.as_str(), md.identifier.as_str()), ("{abc}", "m1"));
        assert_eq!((md.start, md.stop, md.step), (0.0, 2.5, 0.5));
        assert_eq!(md.variables.len(), 2);
        let x = &md.variables[0];
        assert_eq!((x.name.as_str(), x.vr, &x.ty), ("x", 3, &Type::Real));
        assert_eq!(
            (x.len(), x.value_names(), x.numeric_starts()),
            (1, vec!["x"], Some(vec![0.25]))
        );
        assert_eq!(
            (x.min, x.max, x.start.as_deref()),
            (Some(-1.0), Some(1e3), Some("0.25"))
        );
        assert_eq!(md.variables[1].causality, "output");
        assert_eq!(md.variables[1].ty, Type::Integer);
        assert_eq!(md.variables[1].start, None);
    }

    const XML3: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{def}">
  <CoSimulation modelIdentifier="m3"/>
  <DefaultExperiment startTime="1" stopTime="2" stepSize="0.25"/>
  <ModelVariables>
    <Float64 name="f" valueReference="7" causality="input" variability="continuous" min="-2" start="0.5 0 -1">
      <Annotations>
        <Annotation type="org.marine_fmus.elements">
          <Element name="f_a"/>
          <Element name="f_b"/>
          <Element name="f_c"/>
        </Annotation>
      </Annotations>
      <Dimension start="3"/>
    </Float64>
    <String name="file" valueReference="8" causality="parameter" variability="fixed">
      <Start value="a b.csv"/>
    </String>
    <Int32 name="n" valueReference="9" causality="output" variability="discrete"><Dimension start="2"/></Int32>
    <UInt64 name="count" valueReference="10" causality="output" variability="discrete"/>
    <Boolean name="b" valueReference="11" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9"/>
  </ModelStructure>
</fmiModelDescription>
"#;

    #[test]
    fn reads_fmi3_arrays_under_their_fmi2_names() {
        let md = parse(XML3).unwrap();
        assert_eq!(md.standard, Standard::Fmi3);
        assert_eq!((md.token.as_str(), md.identifier.as_str()), ("{def}", "m3"));
        assert_eq!((md.start, md.stop, md.step), (1.0, 2.0, 0.25));
        let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["f", "file", "n", "count", "b"]);
        let f = &md.variables[0];
        assert_eq!((f.vr, &f.ty, f.min, f.max), (7, &Type::Real, Some(-2.0), None));
        assert_eq!((f.len(), f.value_names()), (3, vec!["f_a", "f_b", "f_c"]));
        assert_eq!(f.numeric_starts(), Some(vec![0.5, 0.0, -1.0]));
        assert_eq!(md.variables[1].start.as_deref(), Some("a b.csv"));
        assert_eq!(md.variables[1].ty, Type::String);
        // Without the annotation the elements are named by index.
        assert_eq!(md.variables[2].value_names(), ["n[0]", "n[1]"]);
        assert_eq!(md.variables[3].ty, Type::Other("UInt64".into()));
        assert_eq!((md.variables[4].ty.clone(), md.variables[4].len()), (Type::Boolean, 1));
    }

    #[test]
    fn refuses_fmi3_arrays_it_cannot_name() {
        let two_names = XML3.replace("<Element name=\"f_c\"/>", "");
        assert!(parse(&two_names).unwrap_err().contains("2 element names for 3"));
        let by_parameter = XML3.replace("<Dimension start=\"2\"/>", "<Dimension valueReference=\"8\"/>");
        assert!(parse(&by_parameter).unwrap_err().contains("structural parameter"));
        assert!(parse(&XML3.replace("instantiationToken", "guid")).is_err());
        assert!(parse(&XML3.replace("fmiVersion=\"3.0\"", "fmiVersion=\"1.0\"")).is_err());
    }

    #[test]
    fn refuses_what_it_cannot_read() {
        assert!(parse("<fmiModelDescription guid=\"x\">").is_err());
        assert!(parse(&XML.replace("stopTime=\"2.5\"", "stopTime=\"soon\"")).is_err());
        assert!(parse(&XML.replace("valueReference=\"3\"", "")).is_err());
    }
}
