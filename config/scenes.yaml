# The stand-in person's 22 procedural scenes (format bala-scenes/1, read by
# bala::person::SceneLibrary; the full format is in doc/standin.md, "Scene file format").
#
# Each scene: name, verbs and nouns (WordNet lemmas used by captions and the knowledge graph),
# the objects it uses (reset to their home when it starts), a start pose, an optional setup
# (door angle, drawer opening, lamp switch, objects already in hand), phases and captions.
# A phase names its ground-truth phase, lasts `duration` seconds at the default tempo (walks
# without a duration take as long as their path), and moves any of:
#   walk:  {to: [anchor, x, y], yaw_deg: A | face: anchor, speed: S}   floor goal in the anchor's frame
#   left/right: {to: [anchor, x, y, z], tilt_deg: [roll, pitch, yaw]}  palm target (end of the phase)
#               {keys: [{at: 0.5, to: ...}, {at: 1.0, free: true}]}    several keys, `at` = fraction
#               free                                                  the arm hangs (swings when walking)
#               oscillate: {frame, axis, amplitude, axis2, amplitude2, cycles}   back-and-forth on top
#               arc: {pivot: anchor, angle_deg: A}                     around the pivot's vertical axis
#               swivel_deg: S                                         elbow out/up
#   body:  {lean_deg, twist_deg, drop_m, sit: seat_anchor, stand: true} or {keys: [...]}
#   look:  anchor | ahead
#   grasp: {hand, object, at}   release: hand | {hand, at}   press: {hand, object, at}
#   visible: false              the person leaves the room
# Anchors are the world's (doc/standin.md, "Anchors") or the person's own "body:..." frames. Offsets
# are metres in the anchor's frame (x forward, y left, z up). Timing, amplitudes, offsets,
# start pose and the person vary per seed (config/variations.yaml).
#
# Captions: templates with {slots} filled from the synonym lists; {subject} is a phrase that
# fits the person's appearance ("a man", "a woman in a red top", "someone", ...).
# A variant's `weight` is its relative chance of being drawn for a clip (> 0).
format: bala-scenes/1          # the only format read: bala-scenes/1
captions_per_clip: 5           # captions written for each clip, integer >= 1
subjects:                      # {subject}: by the person's build, sometimes neutral or with the shirt colour
  masculine: ["a man", "a guy", "a young man", "the man"]
  feminine: ["a woman", "a lady", "a young woman", "the woman"]
  neutral: ["someone", "a person", "somebody", "the person"]
  young_masculine: ["a boy"]     # added for people shorter than young_below_m
  young_feminine: ["a girl"]
  young_below_m: 1.68           # standing height below which the young phrases are used too, m
  nouns: [man, guy, boy, woman, lady, girl, person, someone, somebody, shirt, top, hair]

scenes:
  # ------------------------------------------------------------------ the paper's four
  - name: do_nothing
    description: Nobody does anything - the room is empty, or a person just stands around.
    verbs: [happen, move, stand, wait, stay, idle]
    nouns: [room, nothing, nobody, one, anything, kitchen]
    objects: []
    variants:
      - name: empty
        weight: 1
        start: {at: [room_exit, 0, 0], visible: false}
        phases:
          - {name: empty, duration: 10.0, visible: false}
        captions:
          templates:
            - "nothing is happening in the {room}"
            - "nobody is moving in the {room}"
            - "the {room} stays empty"
            - "nothing happens in the empty {room}"
            - "no one is moving in the {room}"
            - "nobody is in the {room} and nothing happens"
          slots:
            room: [room, kitchen]
      - name: idle
        weight: 1
        start: {at: [room_center, -0.3, 0.4], yaw_deg: 10}
        phases:
          - {name: stand, duration: 3.2, look: table_top}
          - {name: look_around, duration: 3.4, look: door_hinge, body: {twist_deg: -12}}
          - {name: stand, duration: 3.4, look: ahead, body: {twist_deg: 0}}
        captions:
          templates:
            - "{subject} is {standing} in the {room}"
            - "{subject} is {standing} around doing nothing"
            - "nothing happens while {subject} {waits}"
            - "{subject} {waits} in the {room}"
            - "{subject} is {standing} quietly in the {room}"
            - "{subject} stands in the {room} and nothing happens"
          slots:
            standing: [standing, waiting, idling, staying]
            waits: [waits, stands, stays, idles]
            room: [room, kitchen]

  - name: wipe_table
    description: Take the cloth from the table, wipe the table top with it, put it back.
    verbs: [wipe, clean, scrub, polish, take]
    nouns: [table, desk, tabletop, cloth, rag, towel]
    objects: [cloth]
    start: {at: [table_edge, -1.3, -1.0], face: table_top}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, -0.26], yaw_deg: 0}
        look: cloth
      - name: reach
        duration: 0.9
        right: {keys: [{at: 0.6, to: [cloth, 0, 0, 0.07]}, {at: 1.0, to: [cloth, 0, 0, 0]}]}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: cloth}}
      - name: wipe
        duration: 4.4
        right:
          to: [table_edge, 0.22, -0.06, 0.035]
          oscillate: {frame: table_edge, axis: [0, 1, 0], amplitude: 0.2, axis2: [1, 0, 0], amplitude2: 0.05, cycles: 3.5}
          swivel_deg: 20
        left: {to: [table_edge, 0.06, 0.16, 0.03]}
        body: {lean_deg: 12}
        look: table_top
      - name: put_down
        duration: 0.8
        right: {to: [cloth_home, 0, 0, 0.005], swivel_deg: 0}
        left: free
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.9, right: free, body: {lean_deg: 0}, look: ahead}
    captions:
      templates:
        - "{subject} is {wiping} the {table}"
        - "{subject} {wipes} the {table} with a {cloth}"
        - "{subject} is {wiping} a {table} with a {cloth}"
        - "{subject} {wipes} a {table}"
        - "{subject} takes a {cloth} and {wipes} the {table}"
        - "{subject} is {wiping} the top of a {table}"
      slots:
        wiping: [wiping, cleaning, scrubbing, polishing]
        wipes: [wipes, cleans, scrubs, polishes]
        table: [table, desk, tabletop]
        cloth: [cloth, rag, towel]

  - name: open_door
    description: Walk to the closed door, take the handle and pull the door open, stepping back.
    verbs: [open, pull, grab]
    nouns: [door, handle, doorway]
    objects: []
    setup: {door: 0.0}
    start: {at: [door_hinge, 1.45, 2.2], face: door_handle}
    phases:
      - name: approach
        walk: {to: [door_hinge, 1.0, 0.45], yaw_deg: -90}
        look: door_handle
      - {name: reach, duration: 0.9, right: {to: [door_handle, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: door_handle}}
      - name: pull
        duration: 2.6
        right: {arc: {pivot: door_hinge, angle_deg: 55}}
        walk: {to: [door_hinge, 0.92, 0.8], yaw_deg: -90}
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.8, right: free}
      - {name: look, duration: 1.2, look: door_hinge}
    captions:
      templates:
        - "{subject} is {opening} the {door}"
        - "{subject} {opens} a {door}"
        - "{subject} {opens} the {door} of the room"
        - "{subject} pulls the {door} open"
        - "{subject} grabs the handle and {opens} the {door}"
      slots:
        opening: [opening, pulling open]
        opens: [opens, pulls open]
        door: [door, front door]

  - name: take_phone
    description: Pick the phone up from the table and look at it, stepping back.
    verbs: [take, pick, grab, look, check, hold]
    nouns: [phone, cellphone, telephone, table, screen]
    objects: [phone]
    start: {at: [table_edge, -1.3, -1.0], face: phone}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, 0.2], yaw_deg: 0}
        look: phone
      - name: reach
        duration: 0.9
        right: {keys: [{at: 0.6, to: [phone, 0, 0, 0.07]}, {at: 1.0, to: [phone, 0, 0, 0]}]}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: phone}}
      - name: lift
        duration: 1.0
        right: {to: [body:chest, 0.25, -0.08, -0.02], tilt_deg: [0, -35, 0]}
      - name: look_at_phone
        duration: 2.8
        right: {oscillate: {frame: body:base, axis: [0, 0, 1], amplitude: 0.012, cycles: 3}}
      - name: step_back
        walk: {to: [body:base, -0.5, 0.0]}
    captions:
      templates:
        - "{subject} is {taking} a {phone} from the table"
        - "{subject} {takes} the {phone}"
        - "{subject} {takes} a {phone} and looks at it"
        - "{subject} is {taking} the {phone} off the table"
        - "{subject} {takes} the {phone} and checks the screen"
      slots:
        taking: [taking, picking up, grabbing]
        takes: [takes, picks up, grabs]
        phone: [phone, cellphone, telephone]

  # ------------------------------------------------------------------ neighbours of the four
  - name: close_door
    description: Walk to the open door, take the handle and push the door shut, stepping in.
    verbs: [close, shut, push, grab]
    nouns: [door, handle, doorway]
    objects: []
    setup: {door: 0.96}
    start: {at: [door_hinge, 1.45, 2.2], face: door_handle}
    phases:
      - name: approach
        walk: {to: [door_hinge, 0.92, 0.8], yaw_deg: -90}
        look: door_handle
      - {name: reach, duration: 0.9, right: {to: [door_handle, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: door_handle}}
      - name: push
        duration: 2.6
        right: {arc: {pivot: door_hinge, angle_deg: -55}}
        walk: {to: [door_hinge, 1.0, 0.45], yaw_deg: -90}
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.8, right: free}
      - {name: look, duration: 1.2, look: door_hinge}
    captions:
      templates:
        - "{subject} is {closing} the {door}"
        - "{subject} {closes} a {door}"
        - "{subject} {closes} the {door} of the room"
        - "{subject} pushes the {door} shut"
        - "{subject} grabs the handle and {closes} the {door}"
      slots:
        closing: [closing, shutting]
        closes: [closes, shuts]
        door: [door, front door]

  - name: put_down_phone
    description: Walk to the table with the phone in hand, put it down there.
    verbs: [put, place, set, lay, leave]
    nouns: [phone, cellphone, telephone, table]
    objects: [phone]
    setup: {hold: {right: phone}}
    start: {at: [table_edge, -1.3, -1.0], face: table_top, right: [body:chest, 0.25, -0.08, -0.02]}
    phases:
      - {name: look_at_phone, duration: 1.4, look: phone, right: {tilt_deg: [0, -35, 0]}}
      - name: approach
        walk: {to: [table_edge, -0.36, 0.2], yaw_deg: 0}
        look: phone_home
      - name: put_down
        duration: 1.1
        right: {keys: [{at: 0.6, to: [phone_home, 0, 0, 0.07], tilt_deg: [0, 0, 0]}, {at: 1.0, to: [phone_home, 0, 0, 0.005]}]}
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.9, right: free, look: ahead}
      - name: step_back
        walk: {to: [body:base, -0.5, 0.0]}
    captions:
      templates:
        - "{subject} is {putting} a {phone} on the table"
        - "{subject} {puts} the {phone} on the table"
        - "{subject} {puts} a {phone} on a table"
        - "{subject} is {putting} the {phone} on the table"
        - "{subject} leaves the {phone} on the table"
      slots:
        putting: [putting down, placing, setting down, laying down]
        puts: [puts down, places, sets down, lays down]
        phone: [phone, cellphone, telephone]

  - name: answer_phone
    description: Pick the phone up from the table, hold it to the ear and talk.
    verbs: [answer, talk, speak, call, pick, take]
    nouns: [phone, cellphone, telephone, call, ear]
    objects: [phone]
    start: {at: [table_edge, -1.3, -1.0], face: phone}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, 0.2], yaw_deg: 0}
        look: phone
      - name: reach
        duration: 0.9
        right: {keys: [{at: 0.6, to: [phone, 0, 0, 0.07]}, {at: 1.0, to: [phone, 0, 0, 0]}]}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: phone}}
      - name: lift_to_ear
        duration: 1.2
        right: {to: [body:ear_right, 0.03, -0.03, -0.02], tilt_deg: [-70, 0, 0]}
        look: ahead
      - name: talk
        duration: 3.6
        left:
          to: [body:chest, 0.22, 0.12, -0.12]
          oscillate: {frame: body:base, axis: [0, 1, 0], amplitude: 0.05, axis2: [0, 0, 1], amplitude2: 0.03, cycles: 2.5}
        body: {keys: [{at: 0.5, twist_deg: 12}, {at: 1.0, twist_deg: -6}]}
    captions:
      templates:
        - "{subject} is {answering} the {phone}"
        - "{subject} {answers} a {phone}"
        - "{subject} is talking on the {phone}"
        - "{subject} picks up the {phone} and talks"
        - "{subject} takes a call on the {phone}"
      slots:
        answering: [answering, picking up]
        answers: [answers, picks up]
        phone: [phone, cellphone, telephone]

  - name: sweep_floor
    description: Take the broom from its holder, turn round and sweep the floor.
    verbs: [sweep, clean, brush, take]
    nouns: [floor, broom, ground]
    objects: [broom]
    start: {at: [broom, -1.6, 0.8], face: broom}
    phases:
      - name: approach
        walk: {to: [broom, -0.42, 0.0], yaw_deg: 0}
        look: broom
      - {name: reach, duration: 0.9, right: {to: [broom, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: broom}}
      - name: take
        duration: 1.0
        right: {to: [body:base, 0.3, -0.14, 1.0]}
      - name: turn
        walk: {to: [body:base, -0.25, 0.0], yaw_deg: 180}
        right: {to: [body:base, 0.32, -0.12, 0.96], tilt_deg: [0, -30, 0]}
        left: {to: [body:base, 0.17, -0.12, 1.2]}
        look: ahead
      - name: sweep
        duration: 4.0
        right:
          to: [body:base, 0.34, -0.1, 0.93]
          tilt_deg: [0, -32, 0]
          oscillate: {frame: body:base, axis: [0, 1, 0], amplitude: 0.2, cycles: 4}
        left:
          to: [body:base, 0.18, -0.1, 1.18]
          oscillate: {frame: body:base, axis: [0, 1, 0], amplitude: 0.1, cycles: 4}
        body: {lean_deg: 14}
    captions:
      templates:
        - "{subject} is {sweeping} the {floor}"
        - "{subject} {sweeps} the {floor} with a {broom}"
        - "{subject} is {sweeping} the {floor} with a {broom}"
        - "{subject} {sweeps} the {floor}"
        - "{subject} takes a {broom} and {sweeps} the {floor}"
      slots:
        sweeping: [sweeping, cleaning, brushing]
        sweeps: [sweeps, cleans, brushes]
        floor: [floor, ground]
        broom: [broom, brush]

  - name: open_drawer
    description: Walk to the cabinet, pull its drawer open and look inside.
    verbs: [open, pull, look]
    nouns: [drawer, cabinet, dresser, handle]
    objects: []
    setup: {drawer: 0.0}
    start: {at: [drawer_handle, 1.5, 0.8], face: drawer_handle}
    phases:
      - name: approach
        walk: {to: [drawer_handle, 0.5, 0.0], yaw_deg: 180}
        look: drawer_handle
      - {name: reach, duration: 1.0, right: {to: [drawer_handle, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: drawer_handle}}
      - {name: pull, duration: 1.5, right: {to: [drawer_handle, 0.3, 0, 0]}}
      - {name: look_inside, duration: 2.0, look: drawer_handle}
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.9, right: free, look: ahead}
    captions:
      templates:
        - "{subject} is {opening} a {drawer}"
        - "{subject} {opens} the {drawer}"
        - "{subject} {opens} a {drawer} and looks inside"
        - "{subject} is {opening} the {drawer} of a {cabinet}"
        - "{subject} pulls out a {drawer}"
      slots:
        opening: [opening, pulling open]
        opens: [opens, pulls open]
        drawer: [drawer]
        cabinet: [cabinet, dresser]

  - name: pick_up_book
    description: Pick a book up from the table and read it, holding it with both hands.
    verbs: [pick, take, read, hold, lift]
    nouns: [book, table, novel]
    objects: [book]
    start: {at: [table_edge, -1.3, 0.9], face: book}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, 0.42], yaw_deg: 0}
        look: book
      - name: reach
        duration: 0.9
        right: {keys: [{at: 0.6, to: [book, 0, 0, 0.07]}, {at: 1.0, to: [book, 0, 0, 0]}]}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: book}}
      - name: lift
        duration: 1.1
        right: {to: [body:chest, 0.24, -0.05, 0.0], tilt_deg: [0, -50, 0]}
        left: {to: [body:chest, 0.24, 0.12, 0.0]}
      - name: read
        duration: 3.2
        look: book
        body: {keys: [{at: 0.5, twist_deg: 5}, {at: 1.0, twist_deg: 0}]}
      - name: step_back
        walk: {to: [body:base, -0.4, 0.0]}
    captions:
      templates:
        - "{subject} is {picking} a {book}"
        - "{subject} {picks} the {book} from the table"
        - "{subject} {picks} a {book} and reads it"
        - "{subject} is reading a {book}"
        - "{subject} {picks} the {book} off the table"
      slots:
        picking: [picking up, lifting, taking]
        picks: [picks up, lifts, takes]
        book: [book, novel]

  - name: pour_water
    description: Lift the bottle, pour water into the cup on the table, put the bottle back.
    verbs: [pour, fill]
    nouns: [water, cup, glass, bottle, table]
    objects: [bottle, cup]
    start: {at: [table_edge, -1.3, -0.9], face: bottle}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, 0.13], yaw_deg: 0}
        look: bottle
      - {name: reach, duration: 0.9, right: {to: [bottle, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: bottle}}
      - {name: lift, duration: 0.9, right: {to: [cup, 0.0, -0.1, 0.2]}, look: cup}
      - name: pour
        duration: 2.8
        right: {keys: [{at: 0.3, tilt_deg: [-80, 0, 0]}, {at: 0.75, tilt_deg: [-85, 0, 0]}, {at: 1.0, tilt_deg: [0, 0, 0]}]}
        left: {to: [table_edge, 0.12, 0.25, 0.03]}
      - {name: put_back, duration: 0.9, right: {to: [bottle_home, 0, 0, 0.005]}, left: free}
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.8, right: free, look: cup}
    captions:
      templates:
        - "{subject} is {pouring} {water} into a {cup}"
        - "{subject} {pours} {water} into the {cup}"
        - "{subject} {pours} {water} from a bottle"
        - "{subject} is filling a {cup} with {water}"
        - "{subject} {pours} {water} into a {cup} on the table"
      slots:
        pouring: [pouring]
        pours: [pours]
        water: [water, some water]
        cup: [cup, glass]

  - name: drink_from_cup
    description: Lift the cup from the table, drink from it, put it back.
    verbs: [drink, sip, pick]
    nouns: [cup, mug, coffee, tea, water, glass]
    objects: [cup]
    start: {at: [table_edge, -1.3, -1.0], face: cup}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, 0.04], yaw_deg: 0}
        look: cup
      - {name: reach, duration: 0.9, right: {to: [cup, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: cup}}
      - name: lift
        duration: 1.0
        right: {to: [body:mouth, 0.13, -0.03, -0.07]}
        look: ahead
      - name: drink
        duration: 2.8
        right: {keys: [{at: 0.3, to: [body:mouth, 0.07, 0.0, -0.03], tilt_deg: [0, -45, 0]}, {at: 0.8, to: [body:mouth, 0.07, 0.0, -0.02], tilt_deg: [0, -60, 0]}, {at: 1.0, to: [body:mouth, 0.13, -0.03, -0.07], tilt_deg: [0, 0, 0]}]}
      - {name: put_back, duration: 1.0, right: {to: [cup_home, 0, 0, 0.005]}, look: cup_home}
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.8, right: free, look: ahead}
    captions:
      templates:
        - "{subject} is {drinking} from a {cup}"
        - "{subject} {drinks} from the {cup}"
        - "{subject} {drinks} {coffee} from a {cup}"
        - "{subject} is {drinking} {coffee}"
        - "{subject} picks up a {cup} and {drinks}"
      slots:
        drinking: [drinking, sipping]
        drinks: [drinks, sips]
        cup: [cup, mug, glass]
        coffee: [coffee, tea, water]

  - name: cut_bread
    description: Take the knife, hold the loaf with the other hand and saw off a slice.
    verbs: [cut, slice, saw]
    nouns: [bread, loaf, knife, slice, table]
    objects: [knife, bread]
    start: {at: [table_edge, -1.3, -1.1], face: bread}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, -0.14], yaw_deg: 0}
        look: knife
      - name: reach
        duration: 0.9
        right: {to: [knife, 0, 0, 0]}
        left: {to: [bread, 0, 0.07, 0.0]}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: knife}, look: bread}
      - name: cut
        duration: 4.2
        right:
          keys: [{at: 0.2, to: [bread, -0.02, -0.1, 0.03]}, {at: 1.0, to: [bread, -0.02, -0.1, -0.05]}]
          oscillate: {frame: table_edge, axis: [1, 0, 0], amplitude: 0.06, cycles: 6}
        body: {lean_deg: 12}
      - {name: put_down, duration: 0.9, right: {to: [knife_home, 0, 0, 0.005]}, left: free}
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.8, right: free, body: {lean_deg: 0}}
    captions:
      templates:
        - "{subject} is {cutting} {some_bread}"
        - "{subject} {cuts} the {bread} with a {knife}"
        - "{subject} is {cutting} a loaf of bread"
        - "{subject} {cuts} a slice of {some_bread}"
        - "{subject} is {cutting} {some_bread} with a {knife}"
      slots:
        cutting: [cutting, slicing]
        cuts: [cuts, slices]
        bread: [bread, loaf]
        some_bread: [bread, the bread, a loaf]
        knife: [knife, bread knife]

  - name: eat_apple
    description: Take the apple from the table and eat it, bite after bite.
    verbs: [eat, bite, chew, munch, take, pick]
    nouns: [apple, fruit, bite, table]
    objects: [apple]
    start: {at: [table_edge, -1.3, 1.0], face: apple}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, 0.3], yaw_deg: 0}
        look: apple
      - {name: reach, duration: 1.0, right: {to: [apple, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: apple}}
      - {name: lift, duration: 1.0, right: {to: [body:mouth, 0.1, -0.02, -0.03]}, look: ahead}
      - name: bite
        duration: 3.0
        right:
          to: [body:mouth, 0.1, -0.02, -0.03]
          oscillate: {frame: body:base, axis: [1, 0, 0], amplitude: 0.04, axis2: [0, 0, 1], amplitude2: 0.02, cycles: 3}
      - {name: chew, duration: 1.6, right: {to: [body:chest, 0.2, -0.06, -0.12]}}
    captions:
      templates:
        - "{subject} is {eating} an {apple}"
        - "{subject} {eats} an {apple}"
        - "{subject} takes a bite of an {apple}"
        - "{subject} is {eating} a {fruit}"
        - "{subject} picks up an {apple} and {eats} it"
      slots:
        eating: [eating, biting into, munching on]
        eats: [eats, bites into, munches on]
        apple: [apple, red apple, green apple]
        fruit: [fruit, piece of fruit]

  - name: sit_down
    description: Walk to the chair, turn round and sit down on it.
    verbs: [sit, rest, take, walk]
    nouns: [chair, seat]
    objects: [chair]
    start: {at: [chair_seat, 1.1, 0.95], face: chair_seat}
    phases:
      - name: approach
        walk: {to: [chair_seat, 0.4, 0.0], yaw_deg: 0}
        look: chair_seat
      - name: sit
        duration: 1.8
        body: {keys: [{at: 0.45, lean_deg: 30}, {at: 1.0, sit: chair_seat}]}
        left: {to: [body:pelvis, 0.3, 0.14, 0.1]}
        right: {to: [body:pelvis, 0.3, -0.14, 0.1]}
        look: ahead
      - {name: settle, duration: 1.5, body: {lean_deg: -4}}
      - {name: rest, duration: 3.0, look: table_top}
    captions:
      templates:
        - "{subject} is {sitting} on a {chair}"
        - "{subject} {sits} on the {chair}"
        - "{subject} {sits} in a {chair}"
        - "{subject} takes a seat"
        - "{subject} walks to a {chair} and {sits}"
      slots:
        sitting: [sitting down, taking a seat]
        sits: [sits down, sits]
        chair: [chair, seat]

  - name: stand_up
    description: Sit on the chair for a moment, then stand up and walk away from it.
    verbs: [stand, rise, get, leave]
    nouns: [chair, seat]
    objects: [chair]
    start: {at: [chair_seat, 0.4, 0.0], yaw_deg: 0, sit: chair_seat, left: [body:pelvis, 0.3, 0.14, 0.1], right: [body:pelvis, 0.3, -0.14, 0.1]}
    phases:
      - {name: sit, duration: 2.2, look: table_top}
      - name: stand_up
        duration: 1.8
        body: {keys: [{at: 0.4, lean_deg: 35}, {at: 1.0, stand: true}]}
        left: free
        right: free
        look: ahead
      - name: walk_away
        walk: {to: [chair_seat, 1.1, 0.95], face: table_top}
      - {name: stand, duration: 1.0}
    captions:
      templates:
        - "{subject} is {standing} from a {chair}"
        - "{subject} {stands} from the {chair}"
        - "{subject} {stands} and walks away from the {chair}"
        - "{subject} is getting up from the {chair}"
        - "{subject} rises from a {chair}"
      slots:
        standing: [standing up, getting up]
        stands: [stands up, gets up]
        chair: [chair, seat]

  - name: walk_across
    description: Walk across the room, stop, and walk back to the middle.
    verbs: [walk, cross, stroll, go]
    nouns: [room, kitchen, floor]
    objects: []
    start: {at: [room_center, -0.45, 1.75], yaw_deg: -90}
    phases:
      - name: walk
        walk: {to: [room_center, 0.1, -1.55], yaw_deg: -90}
        look: ahead
      - {name: pause, duration: 0.8, look: lamp}
      - name: walk_back
        walk: {to: [room_center, 0.2, 0.0], yaw_deg: 0}
        look: ahead
      - {name: stand, duration: 0.8}
    captions:
      templates:
        - "{subject} is {walking} across the {room}"
        - "{subject} {walks} across the {room}"
        - "{subject} {walks} through the {room}"
        - "{subject} is {walking} in the {room}"
        - "{subject} crosses the {room}"
      slots:
        walking: [walking, strolling]
        walks: [walks, strolls, goes]
        room: [room, kitchen]

  - name: wave_hand
    description: Walk to the middle of the room, face the robot and wave.
    verbs: [wave, greet, raise, say]
    nouns: [hand, arm, hello, camera, robot]
    objects: []
    start: {at: [room_center, -0.4, 1.3], face: room_center}
    phases:
      - name: approach
        walk: {to: [room_center, 0.0, 0.0], yaw_deg: 0}
        look: ahead
      - {name: raise, duration: 0.8, right: {to: [body:shoulder_right, 0.1, -0.2, 0.42], swivel_deg: 40}}
      - name: wave
        duration: 3.4
        right:
          to: [body:shoulder_right, 0.1, -0.2, 0.42]
          oscillate: {frame: body:base, axis: [0, 1, 0], amplitude: 0.13, cycles: 4}
      - {name: lower, duration: 0.9, right: free}
      - {name: stand, duration: 1.4}
    captions:
      templates:
        - "{subject} is {waving} a {hand}"
        - "{subject} {waves} a {hand}"
        - "{subject} {waves} at the {camera}"
        - "{subject} is waving hello"
        - "{subject} {waves} at the {camera} with one {hand}"
      slots:
        waving: [waving, raising]
        waves: [waves]
        hand: [hand, arm]
        camera: [camera, robot]

  - name: push_chair
    description: Take the chair by its backrest and push it forward along the floor.
    verbs: [push, move, slide, shove]
    nouns: [chair, seat, floor]
    objects: [chair]
    start: {at: [chair_back, -0.3, 1.0], face: chair_back}
    phases:
      - name: approach
        walk: {to: [chair_back, -0.42, 0.06], yaw_deg: 0}
        look: chair_back
      - name: reach
        duration: 1.0
        right: {to: [chair_back, 0, -0.04, 0]}
        left: {to: [chair_back, 0, 0.17, 0]}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: chair_back}}
      - name: push
        duration: 2.6
        walk: {to: [chair_back, 0.08, 0.06], yaw_deg: 0}
        right: {to: [chair_back, 0.5, -0.04, 0]}
        left: {to: [chair_back, 0.5, 0.17, 0]}
        look: chair_seat
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.9, right: free, left: free}
      - name: step_back
        walk: {to: [body:base, -0.35, 0.0]}
        look: ahead
    captions:
      templates:
        - "{subject} is {pushing} a {chair}"
        - "{subject} {pushes} the {chair}"
        - "{subject} {pushes} a {chair} across the floor"
        - "{subject} is {pushing} the {chair} forward"
        - "{subject} moves a {chair}"
      slots:
        pushing: [pushing, moving, sliding]
        pushes: [pushes, moves, slides, shoves]
        chair: [chair, seat]

  - name: throw_ball
    description: Take the ball from the table, turn, wind up and throw it across the room.
    verbs: [throw, toss, pitch, pick]
    nouns: [ball, table]
    objects: [ball]
    start: {at: [table_edge, -1.4, -1.2], face: ball}
    phases:
      - name: approach
        walk: {to: [table_edge, -0.36, -0.42], yaw_deg: 0}
        look: ball
      - {name: reach, duration: 0.9, right: {to: [ball, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: ball}}
      - name: turn
        walk: {to: [body:base, -0.45, 0.0], yaw_deg: -80}
        right: {to: [body:base, 0.25, -0.25, 1.0]}
        look: ahead
      - {name: wind_up, duration: 0.8, right: {to: [body:shoulder_right, -0.25, -0.1, 0.15], swivel_deg: 30}}
      - name: throw
        duration: 0.4
        right: {to: [body:shoulder_right, 0.55, 0.05, 0.05], swivel_deg: 0}
        release: {hand: right, at: 0.5}
      - {name: follow_through, duration: 0.8, right: free, look: ball}
      - {name: watch, duration: 1.5, look: ball}
    captions:
      templates:
        - "{subject} is {throwing} a {ball}"
        - "{subject} {throws} the {ball}"
        - "{subject} {throws} a {ball} across the room"
        - "{subject} picks up a {ball} and {throws} it"
        - "{subject} is {throwing} the {ball}"
      slots:
        throwing: [throwing, tossing]
        throws: [throws, tosses]
        ball: [ball, small ball, red ball]

  - name: water_plant
    description: Lift the watering can from the floor, water the potted plant, put the can down.
    verbs: [water, pour]
    nouns: [plant, flower, can, pot, water]
    objects: [watering_can]
    start: {at: [watering_can, -0.4, 1.15], face: watering_can}
    phases:
      - name: approach
        walk: {to: [watering_can, 0.18, 0.45], yaw_deg: -90}
        look: watering_can
      - {name: reach, duration: 1.1, right: {to: [watering_can, 0, 0, 0]}}
      - {name: grasp, duration: 0.3, grasp: {hand: right, object: watering_can}}
      - name: lift
        duration: 1.0
        walk: {to: [body:base, 0.0, 0.0], face: plant}
        right: {to: [plant, 0.26, -0.06, 0.42]}
        look: plant
      - name: pour
        duration: 2.4
        right: {keys: [{at: 0.25, tilt_deg: [0, 40, 0]}, {at: 0.8, tilt_deg: [0, 45, 0]}, {at: 1.0, tilt_deg: [0, 0, 0]}]}
      - {name: put_down, duration: 1.0, right: {to: [watering_can_home, 0, 0, 0.005]}, look: watering_can_home}
      - {name: release, duration: 0.3, release: right}
      - {name: retract, duration: 0.7, right: free, look: plant}
    captions:
      templates:
        - "{subject} is {watering} a {plant}"
        - "{subject} {waters} the {plant}"
        - "{subject} {waters} a {plant} with a {can}"
        - "{subject} is {watering} the {plant} in a pot"
        - "{subject} pours water on a {plant}"
      slots:
        watering: [watering]
        waters: [waters]
        plant: [plant, flower, potted plant]
        can: [watering can, can]

  - name: turn_on_lamp
    description: Walk to the floor lamp and press its switch; the lamp lights up.
    verbs: [turn, switch, press, light]
    nouns: [lamp, light, switch, button]
    objects: []
    setup: {lamp_switch: 0}
    start: {at: [lamp_switch, -2.0, 0.7], face: lamp_switch}
    phases:
      - name: approach
        walk: {to: [lamp_switch, -0.42, 0.14], yaw_deg: 0}
        look: lamp_switch
      - {name: reach, duration: 1.0, right: {to: [lamp_switch, -0.02, 0, 0]}}
      - name: press
        duration: 0.6
        right: {keys: [{at: 0.4, to: [lamp_switch, 0.0, 0, 0]}, {at: 1.0, to: [lamp_switch, -0.04, 0, 0]}]}
        press: {hand: right, object: lamp_switch, at: 0.4}
      - {name: retract, duration: 0.9, right: free, look: lamp}
      - {name: look, duration: 1.4}
      - name: step_back
        walk: {to: [body:base, -0.45, 0.0]}
        look: lamp
    captions:
      templates:
        - "{subject} is {turning} a {lamp}"
        - "{subject} {turns} the {lamp}"
        - "{subject} presses the switch of a {lamp}"
        - "{subject} {turns} a {lamp} in the room"
        - "{subject} is {turning} the {lamp}"
      slots:
        turning: [turning on, switching on]
        turns: [turns on, switches on]
        lamp: [lamp, light, floor lamp]
