//! Shadertoy's keyboard texture state, GL-free: which keys are down, which went down this
//! frame, which are toggled.

/// Shadertoy's keyboard texture: 256x3, rows down / pressed this frame / toggled.
#[derive(Clone, Debug, Default)]
pub struct Keyboard {
    down: Vec<bool>,
    pressed: Vec<bool>,
    toggled: Vec<bool>,
    released: Vec<bool>,
}

impl Keyboard {
    /// Key `code` (JavaScript keyCode, 0..255) went down or up.
    pub fn key(&mut self, code: u8, down: bool) {
        self.ensure();
        let i = usize::from(code);
        if down && !self.down[i] {
            self.pressed[i] = true;
            self.toggled[i] = !self.toggled[i];
        }
        if !down && self.down[i] {
            self.released[i] = true;
        }
        self.down[i] = down;
    }

    fn ensure(&mut self) {
        if self.down.len() != 256 {
            *self = Self {
                down: vec![false; 256],
                pressed: vec![false; 256],
                toggled: vec![false; 256],
                released: vec![false; 256],
            };
        }
    }

    /// The texture rows, row 0 (down) first: 255 for set.
    pub fn texels(&mut self) -> Vec<u8> {
        self.ensure();
        [&self.down, &self.pressed, &self.toggled]
            .iter()
            .flat_map(|row| row.iter().map(|b| if *b { 255 } else { 0 }))
            .collect()
    }

    /// [`Self::texels`] and a fourth row: released this frame (the VS Code Shader Toy
    /// extension's `isKeyReleased`).
    pub fn texels_with_released(&mut self) -> Vec<u8> {
        let mut t = self.texels();
        t.extend(self.released.iter().map(|b| if *b { 255 } else { 0 }));
        t
    }

    /// A frame has seen the presses and releases.
    pub fn frame_done(&mut self) {
        self.ensure();
        self.pressed.iter_mut().for_each(|p| *p = false);
        self.released.iter_mut().for_each(|p| *p = false);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keyboard_rows() {
        let mut k = Keyboard::default();
        k.key(65, true);
        let t = k.texels();
        assert_eq!((t[65], t[256 + 65], t[512 + 65]), (255, 255, 255));
        k.frame_done();
        k.key(65, false);
        let t = k.texels();
        assert_eq!((t[65], t[256 + 65], t[512 + 65]), (0, 0, 255));
        assert_eq!(
            k.texels_with_released()[768 + 65],
            255,
            "released this frame"
        );
        k.frame_done();
        assert_eq!(k.texels_with_released()[768 + 65], 0);
        k.key(65, true);
        assert_eq!(k.texels()[512 + 65], 0, "a second press toggles back");
    }
}
