//! A small XML reader for the generated descriptions: elements, their attributes and children,
//! refusing text that is not well formed (a tag closed out of order, one left open, a second
//! root). Enough for what gannet writes (no CDATA, no DTD); comments and the declaration are
//! skipped.

#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    pub name: String,
    pub attributes: Vec<(String, String)>,
    pub children: Vec<Element>,
}

impl Element {
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// The children called `name`.
    pub fn all(&self, name: &str) -> Vec<&Element> {
        self.children.iter().filter(|c| c.name == name).collect()
    }

    /// The one child called `name`.
    pub fn child(&self, name: &str) -> &Element {
        match self.all(name)[..] {
            [one] => one,
            [] => panic!("<{}> has no <{name}>", self.name),
            _ => panic!("<{}> has more than one <{name}>", self.name),
        }
    }
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// The attributes of a start tag's inside (`name a="1" b="2"`).
fn attributes(mut s: &str) -> Result<Vec<(String, String)>, String> {
    let mut out = vec![];
    loop {
        s = s.trim_start();
        if s.is_empty() {
            return Ok(out);
        }
        let eq = s
            .find('=')
            .ok_or_else(|| format!("attribute without a value: {s}"))?;
        let key = s[..eq].trim().to_string();
        let rest = s[eq + 1..].trim_start();
        let quote = rest
            .chars()
            .next()
            .filter(|c| *c == '"' || *c == '\'')
            .ok_or_else(|| format!("attribute {key} is not quoted"))?;
        let end = rest[1..]
            .find(quote)
            .ok_or_else(|| format!("attribute {key} is not closed"))?;
        let value = &rest[1..1 + end];
        if value.contains('<') {
            return Err(format!("attribute {key} holds a raw <"));
        }
        if out.iter().any(|(k, _)| *k == key) {
            return Err(format!("attribute {key} given twice"));
        }
        out.push((key, unescape(value)));
        s = &rest[end + 2..];
    }
}

/// The root element of `text`, or why it is not well formed.
pub fn parse(text: &str) -> Result<Element, String> {
    let mut stack: Vec<Element> = vec![];
    let mut root: Option<Element> = None;
    let mut rest = text;
    while let Some(open) = rest.find('<') {
        if !rest[..open].trim().is_empty() && stack.is_empty() {
            return Err(format!("text outside the root: {:?}", rest[..open].trim()));
        }
        rest = &rest[open..];
        if let Some(r) = rest.strip_prefix("<?") {
            let end = r.find("?>").ok_or("unclosed declaration")?;
            rest = &r[end + 2..];
            continue;
        }
        if let Some(r) = rest.strip_prefix("<!--") {
            let end = r.find("-->").ok_or("unclosed comment")?;
            rest = &r[end + 3..];
            continue;
        }
        let close = rest.find('>').ok_or("unclosed tag")?;
        let tag = &rest[1..close];
        rest = &rest[close + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            let e = stack
                .pop()
                .ok_or_else(|| format!("</{name}> closes nothing"))?;
            if e.name != name.trim() {
                return Err(format!("</{}> closes <{}>", name.trim(), e.name));
            }
            match stack.last_mut() {
                Some(parent) => parent.children.push(e),
                None if root.is_none() => root = Some(e),
                None => return Err(format!("a second root <{}>", e.name)),
            }
            continue;
        }
        let (tag, empty) = match tag.strip_suffix('/') {
            Some(t) => (t, true),
            None => (tag, false),
        };
        let (name, attrs) = tag.split_once(char::is_whitespace).unwrap_or((tag, ""));
        if name.is_empty() {
            return Err("a tag without a name".into());
        }
        let e = Element {
            name: name.to_string(),
            attributes: attributes(attrs)?,
            children: vec![],
        };
        if !empty {
            stack.push(e);
            continue;
        }
        match stack.last_mut() {
            Some(parent) => parent.children.push(e),
            None if root.is_none() => root = Some(e),
            None => return Err(format!("a second root <{}>", e.name)),
        }
    }
    if let Some(open) = stack.last() {
        return Err(format!("<{}> is never closed", open.name));
    }
    if !rest.trim().is_empty() {
        return Err(format!("text after the root: {:?}", rest.trim()));
    }
    root.ok_or_else(|| "no root element".to_string())
}
