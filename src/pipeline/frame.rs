//! The frame a sensor's orientation is told in. A board's channels are its
//! x, y, z, and a rotation is decomposed in them. SEED channels carry
//! their orientation in the last letter of their code (Z up; N or 1
//! north; E or 2 east), and huddle orders them Z, N, E: decomposed in that
//! order, a turn about the vertical would come out as a roll. So SEED
//! components are first put on a right-handed east-north-up frame, where a
//! turn about the vertical is a yaw, as a seismologist reads it.

use nalgebra::Matrix3;

/// Where each axis of the frame is among a sensor's channels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Frame {
    /// East, north, up: the channel index of each (for two horizontal
    /// channels, up is the padded third).
    Enu([usize; 3]),
    /// The channels in their order (a board's x, y, z).
    Channels,
}

impl Frame {
    /// The frame of SEED channels `codes` (2 horizontals, or 2 horizontals
    /// and a vertical), or `Channels` where the codes do not name one
    /// each of east, north (and up).
    pub fn of_seed(codes: &[String]) -> Frame {
        let axis = |c: &String| match c.chars().last() {
            Some('E' | '2') => Some(0),
            Some('N' | '1') => Some(1),
            Some('Z') => Some(2),
            _ => None,
        };
        let mut at = [None; 3];
        for (i, c) in codes.iter().enumerate() {
            match axis(c) {
                Some(a) if c.chars().count() == 3 && at[a].is_none() => at[a] = Some(i),
                _ => return Frame::Channels,
            }
        }
        match (codes.len(), at) {
            (3, [Some(e), Some(n), Some(u)]) => Frame::Enu([e, n, u]),
            (2, [Some(e), Some(n), None]) => Frame::Enu([e, n, 2]),
            _ => Frame::Channels,
        }
    }

    /// What records call it.
    pub fn name(&self) -> &'static str {
        match self {
            Frame::Enu(_) => "ENU",
            Frame::Channels => "channels",
        }
    }

    /// `r` (a rotation in channel order) told in this frame: `P r P^T`.
    pub fn apply(&self, r: &Matrix3<f64>) -> Matrix3<f64> {
        match self {
            Frame::Channels => *r,
            Frame::Enu(at) => Matrix3::from_fn(|a, b| r[(at[a], at[b])]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn codes(c: &[&str]) -> Vec<String> {
        c.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn seed_codes_give_east_north_up() {
        assert_eq!(
            Frame::of_seed(&codes(&["HHZ", "HHN", "HHE"])),
            Frame::Enu([2, 1, 0])
        );
        assert_eq!(
            Frame::of_seed(&codes(&["HHZ", "HH1", "HH2"])),
            Frame::Enu([2, 1, 0])
        );
        assert_eq!(
            Frame::of_seed(&codes(&["HH1", "HH2"])),
            Frame::Enu([1, 0, 2])
        );
        assert_eq!(Frame::of_seed(&codes(&["x", "y", "z"])), Frame::Channels);
        assert_eq!(
            Frame::of_seed(&codes(&["HHU", "HHV", "HHW"])),
            Frame::Channels
        );
        assert_eq!(
            Frame::of_seed(&codes(&["HHZ", "HHN", "HHN"])),
            Frame::Channels
        );
    }

    /// A turn about the vertical in Z, N, E order is a yaw in the frame.
    #[test]
    fn a_turn_about_the_vertical_is_a_yaw() {
        let t = 3f64.to_radians();
        // In E, N, U: Rz(t). The channels are Z, N, E: indices 2, 1, 0.
        let enu = Matrix3::new(t.cos(), -t.sin(), 0.0, t.sin(), t.cos(), 0.0, 0.0, 0.0, 1.0);
        let frame = Frame::of_seed(&codes(&["HHZ", "HHN", "HHE"]));
        let Frame::Enu(at) = frame else { panic!() };
        let mut zne = Matrix3::zeros();
        for a in 0..3 {
            for b in 0..3 {
                zne[(at[a], at[b])] = enu[(a, b)];
            }
        }
        assert!((frame.apply(&zne) - enu).norm() < 1e-15);
    }
}
