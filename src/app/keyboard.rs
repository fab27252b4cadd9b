//! Shadertoy's input conventions from window events: JavaScript key codes for the keyboard
//! texture, and `iMouse` (xy while the left button is down, zw the click position, negative
//! once released).

use winit::keyboard::KeyCode;

/// The JavaScript `keyCode` Shadertoy's keyboard texture is indexed by.
pub fn js_key_code(code: KeyCode) -> Option<u8> {
    use KeyCode as K;
    let letters = [
        K::KeyA,
        K::KeyB,
        K::KeyC,
        K::KeyD,
        K::KeyE,
        K::KeyF,
        K::KeyG,
        K::KeyH,
        K::KeyI,
        K::KeyJ,
        K::KeyK,
        K::KeyL,
        K::KeyM,
        K::KeyN,
        K::KeyO,
        K::KeyP,
        K::KeyQ,
        K::KeyR,
        K::KeyS,
        K::KeyT,
        K::KeyU,
        K::KeyV,
        K::KeyW,
        K::KeyX,
        K::KeyY,
        K::KeyZ,
    ];
    if let Some(i) = letters.iter().position(|k| *k == code) {
        return Some(65 + i as u8);
    }
    let digits = [
        K::Digit0,
        K::Digit1,
        K::Digit2,
        K::Digit3,
        K::Digit4,
        K::Digit5,
        K::Digit6,
        K::Digit7,
        K::Digit8,
        K::Digit9,
    ];
    if let Some(i) = digits.iter().position(|k| *k == code) {
        return Some(48 + i as u8);
    }
    Some(match code {
        K::Backspace => 8,
        K::Tab => 9,
        K::Enter => 13,
        K::ShiftLeft | K::ShiftRight => 16,
        K::ControlLeft | K::ControlRight => 17,
        K::AltLeft | K::AltRight => 18,
        K::Escape => 27,
        K::Space => 32,
        K::ArrowLeft => 37,
        K::ArrowUp => 38,
        K::ArrowRight => 39,
        K::ArrowDown => 40,
        _ => return None,
    })
}

/// `iMouse` after the left button went down (`down`) or up at `cursor`.
pub fn mouse_button(mouse: [f32; 4], cursor: [f32; 2], down: bool) -> [f32; 4] {
    if down {
        [cursor[0], cursor[1], cursor[0], cursor[1]]
    } else {
        [mouse[0], mouse[1], -mouse[2].abs(), -mouse[3].abs()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_and_mouse_signs() {
        assert_eq!(js_key_code(KeyCode::KeyA), Some(65));
        assert_eq!(js_key_code(KeyCode::Digit7), Some(55));
        assert_eq!(js_key_code(KeyCode::ArrowDown), Some(40));
        assert_eq!(js_key_code(KeyCode::F5), None);
        let m = mouse_button([0.0; 4], [10.0, 20.0], true);
        assert_eq!(m, [10.0, 20.0, 10.0, 20.0]);
        let m = mouse_button([15.0, 25.0, 10.0, 20.0], [15.0, 25.0], false);
        assert_eq!(m, [15.0, 25.0, -10.0, -20.0]);
    }
}
