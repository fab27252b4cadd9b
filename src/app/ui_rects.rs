//! Where the overlay drew the controls a script may need to click (`ui-rect NAME`): each
//! frame's rectangles in the control window's pixels, so a test clicks a button through
//! the X server as a hand would, knowing where it is instead of guessing.

use std::collections::BTreeMap;

/// The rectangles drawn in the last overlay frame, by name (`midi:uGlow`).
#[derive(Default)]
pub struct WidgetRects {
    by_name: BTreeMap<String, [f32; 4]>,
}

impl WidgetRects {
    /// Forget the last frame's (a control not drawn this frame is not on screen).
    pub fn clear(&mut self) {
        self.by_name.clear();
    }

    /// Keep `rect` (points) as `name`, the part of it inside `clip` (a scroll area's view),
    /// in pixels; nothing when none of it is visible.
    pub fn record(&mut self, name: String, rect: egui::Rect, clip: egui::Rect, ppp: f32) {
        let seen = rect.intersect(clip);
        if seen.width() > 0.0 && seen.height() > 0.0 {
            let px = [seen.min.x, seen.min.y, seen.width(), seen.height()].map(|v| v * ppp);
            self.by_name.insert(name, px);
        }
    }

    /// The console's answer to `ui-rect NAME`.
    pub fn answer(&self, name: &str) -> String {
        match self.by_name.get(name) {
            Some([x, y, w, h]) => format!("ok x={x:.0} y={y:.0} w={w:.0} h={h:.0}"),
            None => format!(
                "error: no control `{name}` on screen (the panel hidden, scrolled away or no such control); on screen: {}",
                if self.by_name.is_empty() {
                    "none".to_string()
                } else {
                    self.by_name.keys().cloned().collect::<Vec<_>>().join(" ")
                }
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::{pos2, Rect};

    #[test]
    fn a_rect_is_kept_in_pixels_clipped_to_its_view_and_forgotten_each_frame() {
        let mut rects = WidgetRects::default();
        let view = Rect::from_min_max(pos2(0.0, 0.0), pos2(100.0, 50.0));
        rects.record(
            "midi:uA".into(),
            Rect::from_min_max(pos2(10.0, 40.0), pos2(30.0, 60.0)),
            view,
            2.0,
        );
        rects.record(
            "midi:uB".into(),
            Rect::from_min_max(pos2(10.0, 70.0), pos2(30.0, 80.0)),
            view,
            2.0,
        );
        assert_eq!(rects.answer("midi:uA"), "ok x=20 y=80 w=40 h=20");
        assert_eq!(
            rects.answer("midi:uB"),
            "error: no control `midi:uB` on screen (the panel hidden, scrolled away or no such control); on screen: midi:uA"
        );
        rects.clear();
        assert!(rects.answer("midi:uA").ends_with("on screen: none"));
    }
}
