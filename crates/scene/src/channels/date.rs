//! Today's date as a home writes it into a `vec4`, from the system clock in the local time
//! zone (as the homes' browsers read `new Date()`): Shadertoy's `iDate` and glslCanvas's `u_date` count months from 0 and keep
//! the seconds' fraction; ISF's `DATE` (its reference renderer) counts months from 1 and
//! whole seconds, so a file blinking on `fract(DATE.w)` holds still there.

/// How a home writes the date.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DateStyle {
    /// Year, month from 0, day, seconds since midnight with their fraction (Shadertoy,
    /// glslCanvas).
    #[default]
    MonthFromZero,
    /// Year, month from 1, day, whole seconds since midnight (ISF).
    MonthFromOneWholeSeconds,
}

/// Shadertoy's `iDate` now (local time): year, month (0-based), day, seconds since midnight.
pub fn date_now() -> [f32; 4] {
    date_at(now_s(), DateStyle::MonthFromZero)
}

/// Seconds the local clock is ahead of UTC at `unix_s` (the system's time zone; 0 where
/// the C library cannot say).
pub fn local_offset_s(unix_s: f64) -> f64 {
    let t = unix_s.floor() as libc::time_t;
    // SAFETY: `tm` is plain data, zero is a valid value of it; `localtime_r` writes only
    // into it and is thread-safe.
    let mut tm: libc::tm = unsafe { std::mem::zeroed() };
    let ok = unsafe { !libc::localtime_r(&t, &mut tm).is_null() };
    if ok {
        tm.tm_gmtoff as f64
    } else {
        0.0
    }
}

/// Seconds since the Unix epoch, now.
pub fn now_s() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0)
}

/// The date `unix_s` seconds after the epoch, in local time, as `style` writes it.
pub fn date_at(unix_s: f64, style: DateStyle) -> [f32; 4] {
    let unix_s = unix_s + local_offset_s(unix_s);
    let days = (unix_s / 86_400.0).floor() as i64;
    let (y, m, d) = civil_from_days(days);
    let seconds = unix_s - days as f64 * 86_400.0;
    match style {
        DateStyle::MonthFromZero => [y as f32, (m - 1) as f32, d as f32, seconds as f32],
        DateStyle::MonthFromOneWholeSeconds => {
            [y as f32, m as f32, d as f32, seconds.floor() as f32]
        }
    }
}

/// Days since 1970-01-01 → (year, month 1..12, day 1..31) (Howard Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, i64, i64) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_home_writes_the_same_moment_its_own_way() {
        // 2026-12-24 13:14:15.75 UTC, read in this machine's zone.
        let t = 1_798_118_055.75 - local_offset_s(1_798_118_055.75);
        assert_eq!(
            date_at(t, DateStyle::MonthFromZero),
            [2026.0, 11.0, 24.0, 47_655.75]
        );
        assert_eq!(
            date_at(t, DateStyle::MonthFromOneWholeSeconds),
            [2026.0, 12.0, 24.0, 47_655.0]
        );
    }

    #[test]
    fn civil_dates() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(20_436), (2025, 12, 14));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
    }
}
