//! Time as the data carry it: nanoseconds since 1970 in an `i64`, which
//! holds every instant from 1677 to 2262. Formatting and parsing are done
//! by hand, so that every value has a date and no library's range check
//! can panic on a record's time.

/// Days since 1970-01-01 of a year's day `doy` (1-based).
pub fn days_from_year_doy(year: i64, doy: i64) -> i64 {
    // Days before `year`'s 1 January, by the civil-from-days inverse.
    let y = year - 1;
    let days_before = 365 * y + y.div_euclid(4) - y.div_euclid(100) + y.div_euclid(400) - 719_162;
    days_before + doy - 1
}

/// Days in each month of `year` (Gregorian).
pub fn month_lengths(year: i64) -> [i64; 12] {
    let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    let feb = if leap { 29 } else { 28 };
    [31, feb, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31]
}

/// The (year, day of year) of a day count since 1970.
pub fn year_doy(days: i64) -> (i64, i64) {
    // At or below the year (366-day years ahead, 365-day ones behind).
    let mut year = if days >= 0 {
        1970 + days / 366
    } else {
        1970 + days.div_euclid(365) - 1
    };
    while days_from_year_doy(year + 1, 1) <= days {
        year += 1;
    }
    (year, days - days_from_year_doy(year, 1) + 1)
}

/// Formats ns since 1970 as RFC 3339 UTC.
pub fn utc(ns: i64) -> String {
    // By hand: every i64 has a date (1677 to 2262), where SystemTime
    // formatting panics outside 1970 to 9999 or on overflow.
    const DAY_NS: i64 = 86_400_000_000_000;
    let (days, in_day) = (ns.div_euclid(DAY_NS), ns.rem_euclid(DAY_NS));
    let (year, doy) = year_doy(days);
    let lengths = month_lengths(year);
    let (mut month, mut day) = (1, doy);
    for len in lengths {
        if day <= len {
            break;
        }
        day -= len;
        month += 1;
    }
    let secs = in_day / 1_000_000_000;
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}.{:09}Z",
        secs / 3600,
        secs / 60 % 60,
        secs % 60,
        in_day % 1_000_000_000
    )
}

/// ns since 1970 of an ISO 8601 date-time ("2020-01-01T00:00:00.000Z").
pub fn parse_time_ns(s: &str) -> Option<i64> {
    let s = s.trim().trim_end_matches('Z');
    let (date, time) = s.split_once('T').unwrap_or((s, "00:00:00"));
    let d: Vec<i64> = date
        .split('-')
        .map(|x| x.parse().ok())
        .collect::<Option<_>>()?;
    let [y, mo, da] = d[..] else { return None };
    let (hms, frac) = time.split_once('.').unwrap_or((time, ""));
    let t: Vec<i64> = hms
        .split(':')
        .map(|x| x.parse().ok())
        .collect::<Option<_>>()?;
    let (h, mi, se) = match t[..] {
        [h, m, s] => (h, m, s),
        [h, m] => (h, m, 0),
        _ => return None,
    };
    // Years a nanosecond count since 1970 can hold (i64: 1677 to 2262).
    if !(1..=12).contains(&mo) || !(1..=31).contains(&da) || !(1678..=2261).contains(&y) {
        return None;
    }
    if !(0..24).contains(&h) || !(0..60).contains(&mi) || !(0..=60).contains(&se) {
        return None;
    }
    let frac_ns: i64 = if frac.is_empty() {
        0
    } else {
        let digits: String = frac
            .chars()
            .take_while(|c| c.is_ascii_digit())
            .take(9)
            .collect();
        format!("{digits:0<9}").parse().ok()?
    };
    let month_days = month_lengths(y);
    let doy = month_days[..(mo - 1) as usize].iter().sum::<i64>() + da;
    let days = days_from_year_doy(y, doy);
    Some(((days * 24 + h) * 60 + mi) * 60_000_000_000 + se * 1_000_000_000 + frac_ns)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calendar() {
        assert_eq!(days_from_year_doy(1970, 1), 0);
        assert_eq!(days_from_year_doy(2000, 60), 11_016); // 2000-02-29
        assert_eq!(days_from_year_doy(2017, 238), 17_404); // 2017-08-26
        for d in [-106_752, -800, -1, 0, 365, 11_016, 17_404, 20_000, 80_000] {
            let (y, doy) = year_doy(d);
            assert_eq!(days_from_year_doy(y, doy), d);
            assert!((1..=366).contains(&doy));
        }
    }

    #[test]
    fn utc_formats_every_i64_without_panicking() {
        assert_eq!(utc(0), "1970-01-01T00:00:00.000000000Z");
        assert_eq!(
            utc(951_782_400_000_000_001),
            "2000-02-29T00:00:00.000000001Z"
        );
        assert_eq!(utc(-1), "1969-12-31T23:59:59.999999999Z");
        assert_eq!(utc(i64::MAX), "2262-04-11T23:47:16.854775807Z");
        assert_eq!(utc(i64::MIN), "1677-09-21T00:12:43.145224192Z");
        assert_eq!(
            utc(1_781_352_000_000_000_000),
            "2026-06-13T12:00:00.000000000Z"
        );
    }

    #[test]
    fn times() {
        assert_eq!(parse_time_ns("1970-01-01T00:00:00"), Some(0));
        assert_eq!(
            parse_time_ns("2017-08-26T00:00:00.0195Z"),
            Some(1_503_705_600_019_500_000)
        );
        assert_eq!(parse_time_ns("2020-03-01"), Some(1_583_020_800_000_000_000));
        assert_eq!(parse_time_ns("garbage"), None);
    }
}
