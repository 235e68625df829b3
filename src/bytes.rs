//! Fixed-endian (little-endian) byte writer and bounds-checked reader, used for the
//! serialized state of simulations. No read can panic or over-allocate on any input.

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BytesError {
    #[error("state bytes are truncated ({0} bytes)")]
    Truncated(usize),
    #[error("state bytes have inconsistent lengths or values")]
    Length,
}

fn take<'a>(bytes: &'a [u8], at: &mut usize, n: usize) -> Result<&'a [u8], BytesError> {
    let end = at.checked_add(n).ok_or(BytesError::Length)?;
    if end > bytes.len() {
        return Err(BytesError::Truncated(bytes.len()));
    }
    let s = &bytes[*at..end];
    *at = end;
    Ok(s)
}

/// Little-endian writer for model payloads.
#[derive(Default)]
pub struct Writer(pub Vec<u8>);

impl Writer {
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn bool(&mut self, v: bool) {
        self.0.push(v as u8);
    }
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.0.extend_from_slice(s.as_bytes());
    }
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for x in v {
            self.f64(*x);
        }
    }
}

impl Writer {
    /// A section: the 4-byte `tag`, the length of what `body` writes (u64), then that. A
    /// reader that does not know a tag can skip the section ([`Reader::sections`]).
    pub fn section(&mut self, tag: &[u8; 4], body: impl FnOnce(&mut Writer)) {
        let mut inner = Writer::default();
        body(&mut inner);
        self.0.extend_from_slice(tag);
        self.u64(inner.0.len() as u64);
        self.0.extend_from_slice(&inner.0);
    }
}

/// 64-bit FNV-1a hash of values (fingerprints of data a serialized state does not carry
/// itself, e.g. bearing coefficient curves computed from the parameters): equal inputs give
/// equal fingerprints on every platform (bytes are hashed little-endian).
#[derive(Clone, Copy, Debug)]
pub struct Fingerprint(u64);

impl Default for Fingerprint {
    fn default() -> Self {
        Fingerprint(0xcbf2_9ce4_8422_2325)
    }
}

impl Fingerprint {
    pub fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 ^= u64::from(x);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    pub fn f64(&mut self, v: f64) {
        self.bytes(&v.to_bits().to_le_bytes());
    }
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for x in v {
            self.f64(*x);
        }
    }
    pub fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.bytes(s.as_bytes());
    }
    pub fn finish(&self) -> u64 {
        self.0
    }
}

/// Reader matching [`Writer`]; every read is bounds-checked.
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

/// A section of a [`Reader::sections`] list: its tag and its body.
pub type Section<'a> = ([u8; 4], &'a [u8]);

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, at: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], BytesError> {
        take(self.bytes, &mut self.at, n)
    }
    pub fn f64(&mut self) -> Result<f64, BytesError> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().map_err(|_| BytesError::Length)?,
        ))
    }
    pub fn u64(&mut self) -> Result<u64, BytesError> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().map_err(|_| BytesError::Length)?,
        ))
    }
    pub fn i32(&mut self) -> Result<i32, BytesError> {
        Ok(i32::from_le_bytes(
            self.take(4)?.try_into().map_err(|_| BytesError::Length)?,
        ))
    }
    pub fn bool(&mut self) -> Result<bool, BytesError> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(BytesError::Length),
        }
    }
    /// Length prefix, refused if it claims more elements of `elem` bytes than remain.
    fn len(&mut self, elem: usize) -> Result<usize, BytesError> {
        let n = usize::try_from(self.u64()?).map_err(|_| BytesError::Length)?;
        let need = n.checked_mul(elem).ok_or(BytesError::Length)?;
        if need > self.bytes.len() - self.at {
            return Err(BytesError::Truncated(self.bytes.len()));
        }
        Ok(n)
    }
    pub fn str(&mut self) -> Result<String, BytesError> {
        let n = self.len(1)?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| BytesError::Length)
    }
    pub fn f64s(&mut self) -> Result<Vec<f64>, BytesError> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    pub fn bytes(&mut self, n: usize) -> Result<&'a [u8], BytesError> {
        self.take(n)
    }
    /// The rest of the bytes as sections written by [`Writer::section`]: (tag, body) in order.
    /// A tag given twice, or a length beyond the bytes, is refused.
    pub fn sections(&mut self) -> Result<Vec<Section<'a>>, BytesError> {
        let mut out: Vec<Section<'a>> = Vec::new();
        while self.at < self.bytes.len() {
            let tag: [u8; 4] = self.take(4)?.try_into().map_err(|_| BytesError::Length)?;
            let n = self.len(1)?;
            let body = self.take(n)?;
            if out.iter().any(|(t, _)| *t == tag) {
                return Err(BytesError::Length);
            }
            out.push((tag, body));
        }
        Ok(out)
    }

    /// A length prefix (u64) of at most `max` elements of `elem` bytes each, refused when it
    /// claims more than remain.
    pub fn count(&mut self, elem: usize, max: usize) -> Result<usize, BytesError> {
        let n = self.len(elem)?;
        if n > max {
            return Err(BytesError::Length);
        }
        Ok(n)
    }

    pub fn finish(&self) -> Result<(), BytesError> {
        if self.at == self.bytes.len() {
            Ok(())
        } else {
            Err(BytesError::Length)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reader_bounds() {
        let mut w = Writer::default();
        w.f64s(&[1.0, 2.0]);
        w.str("abc");
        let mut r = Reader::new(&w.0);
        assert_eq!(r.f64s().unwrap(), vec![1.0, 2.0]);
        assert_eq!(r.str().unwrap(), "abc");
        r.finish().unwrap();
        // A huge length prefix must be refused before allocating.
        let mut w = Writer::default();
        w.u64(u64::MAX / 2);
        assert!(Reader::new(&w.0).f64s().is_err());
    }
}
