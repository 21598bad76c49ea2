# The split of the 22 scene types into a familiar world and novel procedures.
#
# The familiar types are the world the perception is pretrained on; the novel types are the
# procedures the robot is to meet for the first time, notice as new, ask about and learn in
# a few interactions. Written once, before any figure was measured on it, and never tuned
# afterwards: a change here invalidates every novel-type figure measured before it.
#
# How the novel eight were chosen: the paper's open_door and take_phone, and six more spread
# over the kinds of activity, one or two of each kind, so that every kind has both familiar and
# novel types. Each novel type keeps a familiar neighbour of the same kind (close_door for
# open_door, put_down_phone and answer_phone for take_phone, ...): it is new as a procedure, not
# as a kind of motion, which is what general knowledge gives a robot too.
format: bala-scene-types/1
novel:
  open_door: "whole-body, at the door: walk, grasp a handle, pull and step back (a paper scene); familiar neighbour close_door"
  take_phone: "hand work at the table: pick an object up and look at it (a paper scene); familiar neighbours put_down_phone, answer_phone"
  cut_bread: "hand work at the table with both hands and a tool (knife and loaf); familiar neighbours eat_apple, wipe_table"
  pour_water: "hand work with a carried object over another (bottle over cup); familiar neighbours drink_from_cup, water_plant"
  sit_down: "whole-body posture change at a piece of furniture; familiar neighbour stand_up"
  wave_hand: "a gesture to the robot, arm only, in the middle of the room; familiar neighbours walk_across, turn_on_lamp"
  sweep_floor: "an object carried and used over the floor (broom); familiar neighbours wipe_table, push_chair"
  throw_ball: "an object carried and released across the room; familiar neighbours pick_up_book, push_chair"
familiar:
  - do_nothing        # a paper scene
  - wipe_table        # a paper scene
  - close_door
  - put_down_phone
  - answer_phone
  - open_drawer
  - pick_up_book
  - drink_from_cup
  - eat_apple
  - stand_up
  - walk_across
  - push_chair
  - water_plant
  - turn_on_lamp
