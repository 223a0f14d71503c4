//! The sensor model against its numbers (khepera.md), noise off.

use tth_khepera::{SimConfig, World};
use tth_maze::parse_maze;

fn room(text: &str) -> World {
    World::new(parse_maze(text).unwrap(), SimConfig::with_noise(false))
}

const ROOM: &str =
    "---\n#########\n#.......#\n#.......#\n#...S..G#\n#.......#\n#.......#\n#########\n";

#[test]
fn proximity_follows_the_response_curve() {
    // The east wall's inner face is at x = 8 * 150 = 1200; robot facing east on row 3.
    let wall_x = 1200.0;
    for (d, expected) in [
        (10.0, 1023.0),
        (25.0, 1023.0),
        (30.0, (1023.0f64 * (-5.0f64 / 7.5).exp()).round()),
        (40.0, (1023.0f64 * (-15.0f64 / 7.5).exp()).round()),
        (55.0, (1023.0f64 * (-30.0f64 / 7.5).exp()).round()),
        (61.0, 0.0),
        (90.0, 0.0),
    ] {
        let mut w = room(ROOM);
        let (_, y) = w.maze.centre((3, 4));
        // Sensor 2 sits 25 mm ahead of the centre and looks straight ahead (KSim preset).
        let i = w.add_robot(wall_x - 25.0 - d, y, 0.0, 1);
        let r = w.read(i);
        assert_eq!(r.proximity[2], expected, "front at {d} mm");
        assert_eq!(r.proximity[3], expected, "front at {d} mm");
        // Nothing behind or beside within range.
        assert_eq!(r.proximity[6], 0.0);
        assert_eq!(r.proximity[0], 0.0);
    }
}

#[test]
fn proximity_sees_other_robots_but_never_its_own_body() {
    let mut w = room(ROOM);
    let (x, y) = w.maze.centre((3, 3));
    let a = w.add_robot(x, y, 0.0, 1);
    assert!(w.read(a).proximity.iter().all(|p| *p == 0.0));
    // A second robot 85 mm ahead: sensor 2's axis runs 6 mm beside its centre, so it meets
    // the body 85 - 25 - sqrt(27.5^2 - 6^2) mm from the sensor.
    w.add_robot(x + 85.0, y, 0.0, 2);
    let gap = 85.0 - 25.0 - (27.5f64 * 27.5 - 36.0).sqrt();
    let expected = (1023.0f64 * (-(gap - 25.0) / 7.5).exp()).round();
    assert_eq!(w.read(a).proximity[2], expected);
}

/// The KSim law for one lamp, computed here from the geometry.
fn ksim(r: f64, bearing_deg: f64) -> f64 {
    (500.0 - 450.0 * (1.0 - r / 250.0) * (1.5 * bearing_deg.to_radians()).cos()).max(50.0)
}

#[test]
fn ambient_light_follows_the_ksim_law() {
    // A lamp in the east wall of row 3; its light point is 0.5 mm in front of the wall.
    let text = ROOM.replace("#...S..G#\n", "#...S..GL\n");
    let lamp_x = 1200.0 - 0.5;
    for (dist, yaw_deg) in [
        (60.0, 0.0),
        (120.0, 0.0),
        (120.0, 30.0),
        (200.0, 20.0),
        (120.0, 70.0),
    ] {
        let mut w = room(&text);
        let (_, y) = w.maze.centre((3, 4));
        let yaw = f64::to_radians(yaw_deg);
        // Put sensor 2 (25, 6) at `dist` from the lamp on the lamp's row, rotated by `yaw`.
        let (sx, sy) = (lamp_x - dist, y);
        let (c, s) = (yaw.cos(), yaw.sin());
        let (rx, ry) = (sx - (c * 25.0 - s * 6.0), sy - (s * 25.0 + c * 6.0));
        let i = w.add_robot(rx, ry, yaw, 1);
        let r = w.read(i);
        let expected = if yaw_deg > 60.0 {
            500.0
        } else {
            ksim(dist, -yaw_deg).round()
        };
        assert_eq!(
            r.ambient[2], expected,
            "lamp at {dist} mm, {yaw_deg} degrees off axis"
        );
        // The back sensors face away from the lamp: dark.
        assert_eq!(r.ambient[6], 500.0);
    }
}

#[test]
fn walls_occlude_lamps() {
    // The lamp at (1, 3) lights row 1; the robot in row 3 looks at it through the wall row.
    // (The maze's own start faces east: a start facing a wall is refused; the robot is
    // placed by hand anyway.)
    let text = "cell_mm = 100\nheading = east\n---\n#######\n#..L..#\n#######\n#..SG.#\n#######\n";
    let mut w = room(text);
    let (x, y) = w.maze.centre((3, 3));
    let i = w.add_robot(x, y, std::f64::consts::FRAC_PI_2, 1);
    // The precondition: the west light point is in range and within the sensor's cone.
    let lamp = w.lamps.iter().find(|l| l.x < 300.0).copied().unwrap();
    let (sx, sy, a) = w.sensor_pose(i, 2);
    let (dx, dy) = (lamp.x - sx, lamp.y - sy);
    let bearing = (dy.atan2(dx) - a).to_degrees();
    assert!((dx * dx + dy * dy).sqrt() < 250.0 && bearing.abs() < 60.0);
    assert!(w.occluded(sx, sy, lamp.x, lamp.y));
    assert!(w.read(i).ambient.iter().all(|v| *v == 500.0));
    // Without the wall row between, the same lamp is seen.
    let open = "cell_mm = 100\nheading = east\n---\n#######\n#..L..#\n#.....#\n#..SG.#\n#######\n";
    let mut w2 = room(open);
    let j = w2.add_robot(x, y, std::f64::consts::FRAC_PI_2, 1);
    assert!(w2.read(j).ambient[2] < 450.0);
}
