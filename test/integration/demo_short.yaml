# The shortened demo of test/integration/test_demo_end_to_end.py: the same story as
# config/demo.yaml (paper Fig. 8 and Fig. 9) with tighter time budgets and no final pass;
# the test judges recognition on every clip of a scene shown after it was learned.
phases:
  - title: "Learning wiping the table against doing nothing"
    rotate: [do_nothing, wipe_table]
    learn: [do_nothing, wipe_table]
    stable_clips: 1
    max_seconds: 90
  - title: "Learning opening the door next"
    rotate: [open_door, wipe_table, open_door, do_nothing]
    learn: [open_door]
    stable_clips: 1
    max_seconds: 60
  - title: "Meeting taking the phone, never learned"
    rotate: [take_phone, do_nothing, take_phone, wipe_table]
    learn: [take_phone]
    expect_novel: take_phone
    stable_clips: 1
    max_seconds: 60
skip_seconds: 3.0
novelty_threshold: 0.5
