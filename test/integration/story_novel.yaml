# The second live story of test/integration/test_demo_end_to_end.py (BALA_E2E_STORY=novel,
# make e2e STORY=novel): the shape of demo_short.yaml on four other scenes, three of them novel
# types of config/scene_types.yaml (never in the perception's pretraining), in another world
# (stand-in seed). pick_up_book (familiar) and sweep_floor (novel) are taught against each other,
# then wave_hand (novel), then pour_water (novel) is met untaught and must be flagged as new.
seed: 7
phases:
  - title: "Learning sweeping the floor against picking up the book"
    rotate: [pick_up_book, sweep_floor]
    learn: [pick_up_book, sweep_floor]
    stable_clips: 1
    max_seconds: 90
  - title: "Learning waving a hand next"
    rotate: [wave_hand, sweep_floor, wave_hand, pick_up_book]
    learn: [wave_hand]
    stable_clips: 1
    max_seconds: 60
  - title: "Meeting pouring water, never learned"
    rotate: [pour_water, pick_up_book, pour_water, sweep_floor]
    learn: [pour_water]
    expect_novel: pour_water
    stable_clips: 1
    max_seconds: 60
skip_seconds: 3.0
novelty_threshold: 0.5
