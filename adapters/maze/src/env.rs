//! The grid-level environment: the robot as a cell and a heading on the maze grid, the four
//! behaviours as moves to the next decision point (the planner's [`grid_step`](super::grid_step)), the
//! observation the lamp beside the cell ([`sensation_at`]), under a [`TrialRule`]. What
//! `tth paper --env abstract` and the decision-level sweeps run on a maze: the simulator's
//! trials without the simulator (where perception is right they are the same decisions,
//! rewards and endings; `adapters/khepera/tests/grid_env.rs` checks it).
//!
//! Time is modelled, not simulated: each behaviour costs its nominal control steps
//! ([`Timing`]), so that the time budget binds as it would in the simulator, to within the
//! simulator's slowing down near walls and openings.

use super::grid::{Heading, Maze, Pos};
use super::plan::{plan, sensation_at, turned};
use crate::added::AddedAction;
use crate::rule::{TrialEnding, TrialRule};
use crate::sense::{AddedSense, SenseColumns};
use crate::vocab::{Action, Sensation};
use tth_rl::env::{EnvError, Environment, Episode, Odometry, Outcome, Space, check_start};

/// The nominal control steps a behaviour takes: a cell's travel and a quarter turn on the
/// spot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// Control steps to cross one cell at cruising speed.
    pub steps_per_cell: f64,
    /// Control steps of a quarter turn on the spot.
    pub steps_per_turn: f64,
}

/// A maze as a decision-level environment on its grid.
#[derive(Debug, Clone)]
pub struct GridEnv {
    maze: Maze,
    rule: TrialRule,
    /// Decisions after which the trial is truncated (the rule's by default).
    pub max_decisions: usize,
    /// Modelled control steps after which the trial is truncated (the rule's by default).
    pub max_steps: usize,
    timing: Timing,
    /// Where a trial may start: each decision point of the optimal path, in order (the
    /// simulator's `KheperaEnv` has the same), or the maze's start alone if there is none.
    starts: Vec<(Pos, Heading)>,
    /// Where the robot is and which way it faces; `None` before `reset` and after the end.
    at: Option<(Pos, Heading)>,
    /// Where it was when the trial ended (the observation `stop` leaves).
    last: Sensation,
    decisions: usize,
    steps: f64,
    ending: Option<TrialEnding>,
    /// The robot's dead reckoning since the reset, from its own moves: cells along and to
    /// the left of the start heading, and the quarter turns made (never the cell it is in).
    odo: (f64, f64, i32),
    /// Behaviours gained in mid-life ([`GridEnv::add_action`]), action indices 4 on.
    added: Vec<AddedAction>,
    /// Sensations gained in mid-life ([`GridEnv::add_sense`]), observation columns 4 on.
    senses: SenseColumns,
    /// Cells driven by the move that ended at the current decision (0 at the start).
    last_cells: usize,
}

impl GridEnv {
    /// `maze` under `rule`, its behaviours timed by `timing`.
    pub fn new(maze: Maze, rule: TrialRule, timing: Timing) -> Self {
        let starts = match plan(&maze) {
            Some(events) => events.iter().map(|e| (e.pos, e.heading)).collect(),
            None => vec![(maze.start, maze.heading)],
        };
        GridEnv {
            starts,
            maze,
            rule,
            max_decisions: rule.max_decisions(),
            max_steps: rule.max_steps(),
            timing,
            at: None,
            last: Sensation::NoLight,
            decisions: 0,
            steps: 0.0,
            ending: None,
            odo: (0.0, 0.0, 0),
            added: Vec::new(),
            senses: SenseColumns::default(),
            last_cells: 0,
        }
    }

    /// Gives the robot a new sensation in mid-life and returns its first observation column
    /// (after the four sensations and any sense added before). The sensations keep their
    /// columns, so a network that learned here keeps its meaning with inputs more. A sense
    /// already added keeps its columns.
    pub fn add_sense(&mut self, sense: AddedSense) -> usize {
        self.senses.add(sense)
    }

    /// The sensations added in mid-life, in column order.
    pub fn added_senses(&self) -> &[AddedSense] {
        self.senses.senses()
    }

    /// Gives the robot a new behaviour in mid-life and returns its action index (after the
    /// paper's four and any added before). The paper's actions keep their indices and their
    /// effects, so a network that learned here keeps its meaning with one output more. An
    /// action already added keeps its index.
    pub fn add_action(&mut self, action: AddedAction) -> usize {
        let k = match self.added.iter().position(|&a| a == action) {
            Some(k) => k,
            None => {
                self.added.push(action);
                self.added.len() - 1
            }
        };
        Action::ALL.len() + k
    }

    /// `self` with `actions` added, in order.
    pub fn with_actions(mut self, actions: &[AddedAction]) -> Self {
        for &a in actions {
            self.add_action(a);
        }
        self
    }

    /// The behaviours added in mid-life, in action-index order.
    pub fn added_actions(&self) -> &[AddedAction] {
        &self.added
    }

    fn actions(&self) -> usize {
        Action::ALL.len() + self.added.len()
    }

    pub fn maze(&self) -> &Maze {
        &self.maze
    }

    pub fn rule(&self) -> TrialRule {
        self.rule
    }

    /// The robot's cell and heading (after `reset`, while the trial runs).
    pub fn position(&self) -> Option<(Pos, Heading)> {
        self.at
    }

    /// The modelled control steps of the running (or last) trial.
    pub fn steps(&self) -> f64 {
        self.steps
    }

    /// How the trial ended, once it has.
    pub fn trial_ending(&self) -> Option<TrialEnding> {
        self.ending
    }

    fn observe(&mut self, p: Pos, h: Heading, cells: usize, observation: &mut [f64]) {
        self.last = sensation_at(&self.maze, p, h);
        self.last_cells = cells;
        self.write_last(observation);
    }

    /// The last decision's observation: its lamp, then each added sense's columns.
    fn write_last(&self, observation: &mut [f64]) {
        let n = Sensation::ALL.len();
        observation[..n].copy_from_slice(&self.last.one_hot());
        self.senses.write(self.last_cells, &mut observation[n..]);
    }

    /// Where `action` from `p` facing `h` leads: the next decision point and the cells
    /// travelled. A turn is made in place before the way is tried; a way blocked at once
    /// leaves the robot in `p` (turned), as the simulator's behaviours do.
    fn drive(&self, p: Pos, h2: Heading) -> (Pos, Heading, usize) {
        let mut q = p;
        let mut cells = 0;
        while self.maze.open(q, h2) {
            // `open` guarantees the neighbour exists.
            let Some(n) = self.maze.neighbour(q, h2) else {
                break;
            };
            q = n;
            cells += 1;
            if self.maze.is_decision(q, h2) {
                break;
            }
        }
        (q, h2, cells)
    }
}

/// The unit step after `quarters` quarter turns to the left of the start's heading: what
/// `cos` and `sin` of `quarters` times a right angle round to (without computing them; a
/// rounded `-0.0` is `0.0` here, which the sums it is added to cannot tell apart).
fn quarter_turn_unit(quarters: i32) -> (f64, f64) {
    match quarters.rem_euclid(4) {
        0 => (1.0, 0.0),
        1 => (0.0, 1.0),
        2 => (-1.0, 0.0),
        _ => (0.0, -1.0),
    }
}

impl Environment for GridEnv {
    fn observation_space(&self) -> Space {
        Space::unit_box(self.senses.observation_width())
    }

    fn action_space(&self) -> Space {
        Space::Discrete { n: self.actions() }
    }

    fn action_names(&self) -> Vec<String> {
        let paper = Action::ALL.iter().map(|a| a.name());
        let added = self.added.iter().map(|a| a.name());
        paper.chain(added).map(str::to_string).collect()
    }

    fn start_states(&self) -> usize {
        self.starts.len()
    }

    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        check_start(episode, self.starts.len())?;
        let (p, h) = self.starts[episode.start];
        self.at = Some((p, h));
        self.decisions = 0;
        self.steps = 0.0;
        self.ending = None;
        self.odo = (0.0, 0.0, 0);
        self.observe(p, h, 0, observation);
        Ok(())
    }

    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        // A paper's action, or (`Err`) an added one.
        let a = match Action::from_index(action) {
            Some(a) => Ok(a),
            None => match self.added.get(action - Action::ALL.len()) {
                Some(&added) => Err(added),
                None => {
                    return Err(EnvError::InvalidAction {
                        action,
                        actions: self.actions(),
                    });
                }
            },
        };
        let (p, h) = self.at.ok_or(EnvError::EpisodeOver)?;
        self.decisions += 1;
        if a == Ok(Action::Stop) {
            self.at = None;
            let goal = self.maze.is_goal(p);
            self.ending = Some(if goal {
                TrialEnding::StopRewarded
            } else {
                TrialEnding::StopOutsideGoal
            });
            self.write_last(observation);
            return Ok(Outcome::new(if goal { 1.0 } else { 0.0 }, true));
        }
        let (h2, quarter) = match a {
            Ok(a) => (
                turned(h, a),
                match a {
                    Action::TurnLeft => 1,
                    Action::TurnRight => -1,
                    _ => 0,
                },
            ),
            Err(added) => (added.heading(h), added.quarter_turns()),
        };
        let (q, h2, cells) = self.drive(p, h2);
        let turns = quarter.unsigned_abs() as usize;
        self.odo.2 += quarter;
        let (dx, dy) = quarter_turn_unit(self.odo.2);
        self.odo.0 += cells as f64 * dx;
        self.odo.1 += cells as f64 * dy;
        self.steps +=
            cells as f64 * self.timing.steps_per_cell + turns as f64 * self.timing.steps_per_turn;
        self.observe(q, h2, cells, observation);
        // The grid has no collisions: a robot on it drives corridor middles and stops half a
        // cell before a wall, as the simulator's behaviours do.
        self.ending = if cells == 0 && self.rule.ends_on_no_progress() {
            Some(TrialEnding::NoProgress)
        } else if self.steps > self.max_steps as f64 {
            Some(TrialEnding::TimeBudget)
        } else if self.decisions >= self.max_decisions {
            Some(TrialEnding::DecisionBudget)
        } else {
            None
        };
        let (terminated, truncated) = TrialEnding::flags(self.ending);
        self.at = if terminated || truncated {
            None
        } else {
            Some((q, h2))
        };
        Ok(Outcome {
            reward: 0.0,
            terminated,
            truncated,
        })
    }

    fn ending(&self) -> Option<&'static str> {
        self.ending.map(TrialEnding::name)
    }

    /// Dead reckoning from the moves made (the grid's odometry is exact, as its perception
    /// is), in cells, with half a cell as the distance below which two poses are one place.
    fn odometry(&self) -> Option<Odometry> {
        self.at?;
        Some(Odometry {
            x: self.odo.0,
            y: self.odo.1,
            heading: f64::from(self.odo.2) * std::f64::consts::FRAC_PI_2,
            resolution: 0.5,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_maze;
    use crate::sense::LONG_CORRIDOR_CELLS as LONG;
    use tth_rl::env_suite::check_environment;

    /// The table is what the odometry computed before it: `cos` and `sin` of the quarter
    /// turns, rounded (equal as numbers: a rounded `-0.0` is `0.0`), over far more turns
    /// than any trial makes.
    #[test]
    fn a_quarter_turns_unit_step_is_its_rounded_cosine_and_sine() {
        for k in -100_000..=100_000 {
            let facing = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let (dx, dy) = quarter_turn_unit(k);
            assert_eq!(
                (dx, dy),
                (facing.cos().round(), facing.sin().round()),
                "{k}"
            );
            assert!(dx.to_bits() != (-0.0f64).to_bits() && dy.to_bits() != (-0.0f64).to_bits());
        }
    }

    const TIMING: Timing = Timing {
        steps_per_cell: 30.0,
        steps_per_turn: 10.0,
    };

    /// A T: the start at the bottom facing north, the goal to the left of the junction.
    fn tee() -> Maze {
        parse_maze("heading = north\n---\n#####\n#G..#\n##.##\n##S##\n#####\n").unwrap()
    }

    fn run(env: &mut GridEnv, actions: &[Action]) -> Vec<(Sensation, Outcome)> {
        let mut obs = [0.0; 4];
        env.reset(Episode::default(), &mut obs).unwrap();
        actions
            .iter()
            .map(|a| {
                let o = env.step(a.index(), &mut obs).unwrap();
                let s = Sensation::ALL[tth_rl::explore::argmax(&obs)];
                (s, o)
            })
            .collect()
    }

    #[test]
    fn passes_the_environment_suite() {
        for rule in TrialRule::ALL {
            check_environment(|| GridEnv::new(tee(), rule, TIMING), &[0, 3]);
        }
    }

    #[test]
    fn a_trial_starts_at_any_decision_point_of_the_optimal_path() {
        let maze = tee();
        let events = plan(&maze).unwrap();
        for rule in TrialRule::ALL {
            let mut env = GridEnv::new(maze.clone(), rule, TIMING);
            assert_eq!(env.start_states(), events.len());
            let mut obs = [0.0; 4];
            for (k, e) in events.iter().enumerate() {
                env.reset(Episode::default().from_start(k), &mut obs)
                    .unwrap();
                assert_eq!(env.position(), Some((e.pos, e.heading)), "start {k}");
                assert_eq!(Sensation::ALL[tth_rl::explore::argmax(&obs)], e.sensation);
            }
            assert_eq!(events[0].pos, maze.start);
            let past = Episode::default().from_start(events.len());
            assert!(env.reset(past, &mut obs).is_err());
        }
    }

    #[test]
    fn the_plan_is_rewarded_and_a_wrong_turn_is_lived_through_under_the_papers_rule() {
        use Action::*;
        let mut env = GridEnv::new(tee(), TrialRule::Paper, TIMING);
        let out = run(&mut env, &[MoveForward, TurnLeft, Stop]);
        assert_eq!(out[2].1, Outcome::new(1.0, true));
        assert_eq!(env.trial_ending(), Some(TrialEnding::StopRewarded));
        assert_eq!(env.steps(), 2.0 * 30.0 + 30.0 + 10.0);
        // Right at the junction: the corridor is driven to its end; turning round is two
        // turns; back past the junction to the goal.
        let out = run(
            &mut env,
            &[
                MoveForward,
                TurnRight,
                TurnLeft,
                TurnLeft,
                MoveForward,
                Stop,
            ],
        );
        assert!(out[..5].iter().all(|(_, o)| !o.ended()));
        assert_eq!(env.position(), None);
        assert_eq!(out[5].1, Outcome::new(1.0, true));
        // Facing the wall, a move goes nowhere and is the next decision.
        let out = run(&mut env, &[TurnLeft, MoveForward, Stop]);
        assert!(!out[1].1.ended());
        assert_eq!(out[2].1, Outcome::new(0.0, true));
        assert_eq!(env.trial_ending(), Some(TrialEnding::StopOutsideGoal));
    }

    #[test]
    fn no_progress_ends_the_trial_under_that_rule_and_budgets_truncate() {
        use Action::*;
        let mut env = GridEnv::new(tee(), TrialRule::NoProgress, TIMING);
        let out = run(&mut env, &[TurnLeft]);
        assert_eq!(out[0].1, Outcome::new(0.0, true));
        assert_eq!(env.trial_ending(), Some(TrialEnding::NoProgress));
        let mut env = GridEnv::new(tee(), TrialRule::Paper, TIMING);
        env.max_decisions = 3;
        let out = run(&mut env, &[TurnLeft, TurnLeft, TurnLeft]);
        assert!(out[2].1.truncated && !out[2].1.terminated);
        assert_eq!(env.trial_ending(), Some(TrialEnding::DecisionBudget));
        env.max_steps = 25;
        let out = run(&mut env, &[TurnLeft, TurnLeft, TurnLeft]);
        assert!(!out[1].1.ended() && out[2].1.truncated);
        assert_eq!(env.trial_ending(), Some(TrialEnding::TimeBudget));
    }

    #[test]
    fn turn_back_is_a_fifth_action_that_two_turns_cannot_replace_under_no_progress() {
        use Action::*;
        // The start faces a dead end one cell on: the way to the goal is behind.
        let maze =
            parse_maze("heading = south\n---\n#####\n#G..#\n##.##\n##S##\n##.##\n#####\n").unwrap();
        let mut env = GridEnv::new(maze.clone(), TrialRule::NoProgress, TIMING);
        let mut obs = [0.0; 4];
        env.reset(Episode::default(), &mut obs).unwrap();
        assert!(matches!(
            env.step(4, &mut obs),
            Err(EnvError::InvalidAction { actions: 4, .. })
        ));
        // A quarter turn in the corridor faces a wall: no progress ends the trial.
        run(&mut env, &[TurnLeft]);
        assert_eq!(env.trial_ending(), Some(TrialEnding::NoProgress));
        assert_eq!(env.add_action(AddedAction::TurnBack), 4);
        assert_eq!(env.add_action(AddedAction::TurnBack), 4, "added once");
        assert_eq!(env.action_space(), Space::Discrete { n: 5 });
        assert_eq!(env.action_names()[4], "turn_back");
        check_environment(|| env.clone(), &[0, 4]);
        env.reset(Episode::default(), &mut obs).unwrap();
        let o = env.step(4, &mut obs).unwrap();
        assert!(!o.ended());
        assert_eq!(env.position(), Some(((1, 2), Heading::North)));
        let odo = env.odometry().unwrap();
        assert_eq!(
            (odo.x, odo.y),
            (-2.0, 0.0),
            "two cells back along the start heading"
        );
        assert_eq!(
            env.steps(),
            2.0 * 30.0 + 2.0 * 10.0,
            "two quarter turns' time"
        );
        env.step(TurnLeft.index(), &mut obs).unwrap();
        let o = env.step(Stop.index(), &mut obs).unwrap();
        assert_eq!(o, Outcome::new(1.0, true));
        assert!(matches!(
            env.step(5, &mut obs),
            Err(EnvError::InvalidAction { actions: 5, .. })
        ));
    }

    #[test]
    fn an_added_sense_is_a_column_after_the_lamp_as_the_checker_perceives_the_plan() {
        use crate::family::{Change, Kind, generate_family};
        use crate::sense::sensed_path;
        for kind in Kind::ALL {
            let family = generate_family(kind, 8, 2).unwrap();
            for c in [None, Some(Change::Wall), Some(Change::Start)] {
                let maze = family.get(c).clone();
                let mut env = GridEnv::new(maze.clone(), TrialRule::Paper, TIMING);
                assert_eq!(env.add_sense(AddedSense::CorridorLength), 4);
                assert_eq!(env.add_sense(AddedSense::CorridorLength), 4, "added once");
                assert_eq!(env.observation_space(), Space::unit_box(5));
                let path = sensed_path(&maze, &[AddedSense::CorridorLength], LONG).unwrap();
                let mut obs = [0.0; 5];
                env.reset(Episode::default(), &mut obs).unwrap();
                for (k, (o, a)) in path.iter().enumerate() {
                    assert_eq!(&obs[..], &o[..], "{kind:?} {c:?} event {k}");
                    env.step(*a, &mut obs).unwrap();
                }
                assert_eq!(env.trial_ending(), Some(TrialEnding::StopRewarded));
                check_environment(|| env.clone(), &[0, 3]);
            }
        }
    }
}
