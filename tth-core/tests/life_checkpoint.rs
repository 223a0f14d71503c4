//! A network's life, checkpoints: a run saved and restored continues exactly as if it never
//! stopped, and anything but an intact checkpoint of this format version is refused.

mod common;

use common::fig2_data;
use rand::RngExt;
use tth_core::prelude::*;
use tth_core::{Checkpoint, CheckpointError, EnvelopeError, RngStream, envelope::fnv1a64};

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

fn trainer(epochs: u64) -> SupervisedTrainer {
    SupervisedTrainer::new(TrainerConfig {
        max_epochs: epochs,
        ..TrainerConfig::default()
    })
}

/// A run 6 epochs in (Fig. 2 converges after 13): units grown, statistics mid-flight, and a
/// random stream with draws taken.
fn checkpoint_mid_run() -> Checkpoint {
    let mut net = TthConfig::default().build().unwrap();
    let mut state = TrainState::default();
    trainer(6)
        .train(&mut net, &fig2_data(), &mut state, |_| {})
        .unwrap();
    assert!(state.converged_at.is_none());
    assert!(net.high_level_units() >= 1);
    let mut rng = tth_core::rng::stream(7, DRAWS);
    for _ in 0..5 {
        let _: f64 = rng.random();
    }
    Checkpoint {
        network: net,
        trainer: trainer(6).config,
        train_state: state,
        rngs: vec![RngStream {
            name: "exploration".into(),
            rng,
        }],
    }
}

#[test]
fn decode_gives_back_exactly_what_was_encoded() {
    let ckpt = checkpoint_mid_run();
    let bytes = ckpt.encode().unwrap();
    let back = Checkpoint::decode(&bytes).unwrap();
    assert_eq!(back, ckpt);
    assert_eq!(back.encode().unwrap(), bytes, "re-encoding changes nothing");
    // The random stream continues where it stopped.
    let (mut a, mut b) = (ckpt.rngs[0].rng.clone(), back.rngs[0].rng.clone());
    for _ in 0..10 {
        assert_eq!(a.random::<u64>(), b.random::<u64>());
    }
}

#[test]
fn resumed_training_equals_uninterrupted_training() {
    let data = fig2_data();
    let mut straight = TthConfig::default().build().unwrap();
    let mut straight_state = TrainState::default();
    let straight_report = trainer(20)
        .train(&mut straight, &data, &mut straight_state, |_| {})
        .unwrap();
    assert_eq!(straight_report.converged_at, Some(13));

    let ckpt = Checkpoint::decode(&checkpoint_mid_run().encode().unwrap()).unwrap();
    let (mut net, mut state) = (ckpt.network, ckpt.train_state);
    let report = trainer(14)
        .train(&mut net, &data, &mut state, |_| {})
        .unwrap();
    assert_eq!(report.epochs, straight_report.epochs);
    assert_eq!(report.created, straight_report.created);
    assert_eq!(report.final_evaluation, straight_report.final_evaluation);
    assert_eq!(state, straight_state);
    let bytes = |n: &Tth| {
        Checkpoint {
            network: n.clone(),
            trainer: TrainerConfig::default(),
            train_state: TrainState::default(),
            rngs: Vec::new(),
        }
        .encode()
        .unwrap()
    };
    assert_eq!(bytes(&net), bytes(&straight), "networks differ in some bit");
}

fn reseal(bytes: &mut [u8]) {
    let end = bytes.len() - 8;
    let sum = fnv1a64(&bytes[..end]);
    bytes[end..].copy_from_slice(&sum.to_le_bytes());
}

#[test]
fn damaged_and_foreign_files_are_refused() {
    let good = checkpoint_mid_run().encode().unwrap();
    let mut flipped = good.clone();
    flipped[good.len() / 2] ^= 0x10;
    assert!(matches!(
        Checkpoint::decode(&flipped),
        Err(CheckpointError::Frame(EnvelopeError::Checksum { .. }))
    ));
    let truncated = &good[..good.len() - 100];
    assert!(matches!(
        Checkpoint::decode(truncated),
        Err(CheckpointError::Frame(EnvelopeError::Truncated { .. }))
    ));
    let mut future = good.clone();
    future[8..12].copy_from_slice(&(Checkpoint::FORMAT_VERSION + 1).to_le_bytes());
    reseal(&mut future);
    let e = Checkpoint::decode(&future).unwrap_err();
    assert_eq!(
        e,
        CheckpointError::Frame(EnvelopeError::FutureVersion {
            found: Checkpoint::FORMAT_VERSION + 1,
            supported: Checkpoint::FORMAT_VERSION
        })
    );
    assert!(e.to_string().contains("newer"), "{e}");
    let text = br#"{"inputs": 4, "outputs": 4, "sequences": []}"#;
    assert!(matches!(
        Checkpoint::decode(text),
        Err(CheckpointError::Frame(EnvelopeError::WrongKind { .. }))
    ));
    assert!(matches!(
        Checkpoint::decode(b""),
        Err(CheckpointError::Frame(EnvelopeError::WrongKind { .. }))
    ));
    let mut longer = good.clone();
    longer.push(0);
    assert!(matches!(
        Checkpoint::decode(&longer),
        Err(CheckpointError::Frame(EnvelopeError::TrailingBytes {
            extra: 1
        }))
    ));
}

#[test]
fn no_single_flipped_byte_is_accepted() {
    let good = checkpoint_mid_run().encode().unwrap();
    for at in 0..good.len() {
        for bit in [0x01u8, 0x80] {
            let mut bad = good.clone();
            bad[at] ^= bit;
            assert!(
                Checkpoint::decode(&bad).is_err(),
                "byte {at} flipped by {bit:#x} accepted"
            );
        }
    }
}

#[test]
fn a_resealed_payload_that_does_not_decode_is_refused_not_a_panic() {
    let good = checkpoint_mid_run().encode().unwrap();
    // Damage the payload behind the checksum's back: the decoder and the shape check must
    // still refuse it cleanly.
    for at in (20..good.len() - 8).step_by(7) {
        let mut bad = good.clone();
        bad[at] = bad[at].wrapping_add(0x41);
        reseal(&mut bad);
        if let Ok(ckpt) = Checkpoint::decode(&bad) {
            // A value changed but the structure is intact: the network must still run.
            let mut net = ckpt.network;
            let _ = net.step(&[1.0, 0.0, 0.0, 0.0]);
        }
    }
}

/// The shipped format-2 file (the Fig. 2 run after 6 epochs, before the step-size choice
/// moved the format to 3) is refused by its version, not misread; a checkpoint of this format
/// reads back as one unit per step, and every-weight growth survives the round trip.
#[test]
fn units_per_step_survives_a_checkpoint_and_format_2_is_refused() {
    let bytes = std::fs::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/format2-fig2-epoch6.ckpt"),
    )
    .unwrap();
    let refused = Checkpoint::decode(&bytes).unwrap_err().to_string();
    assert!(refused.contains('2'), "{refused}");
    let old = Checkpoint::decode(&checkpoint_mid_run().encode().unwrap()).unwrap();
    assert_eq!(old, checkpoint_mid_run());
    assert_eq!(
        old.network.config().growth.units_per_step,
        tth_core::UnitsPerStep::OnePerUnit
    );
    let mut every = old.clone();
    let growth = tth_core::GrowthConfig {
        units_per_step: tth_core::UnitsPerStep::EveryWeight,
        ..every.network.config().growth.clone()
    };
    every.network.set_growth(growth).unwrap();
    let back = Checkpoint::decode(&every.encode().unwrap()).unwrap();
    assert_eq!(back, every, "every-weight growth survives a checkpoint");
}

/// A network with softmax outputs comes back from a checkpoint with them, and steps as before.
#[test]
fn the_softmax_output_survives_a_checkpoint() {
    let mut net = TthConfig::new(3, 3)
        .with_output(tth_core::OutputLayer::Softmax)
        .build()
        .unwrap();
    for k in 0..20 {
        let mut input = [0.0; 3];
        input[k % 3] = 1.0;
        net.step(&input).unwrap();
        let mut target = [0.0; 3];
        target[(k + 1) % 3] = 1.0;
        net.learn_targets(&target).unwrap();
    }
    let mut back = Tth::from_bytes(&net.to_bytes().unwrap()).unwrap();
    assert_eq!(back, net);
    assert_eq!(back.config().output, tth_core::OutputLayer::Softmax);
    let out = back.step(&[1.0, 0.0, 0.0]).unwrap().to_vec();
    assert_eq!(out, net.step(&[1.0, 0.0, 0.0]).unwrap());
    assert!((out.iter().sum::<f64>() - 1.0).abs() < 1e-12, "{out:?}");
}
