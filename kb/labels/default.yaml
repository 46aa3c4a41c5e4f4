# Label map for segment lists (seed 001, III: a demonstration as a sequence of manipulation segments).
# A dataset label is parsed generically as  verb _ object [_ preposition _ target]  (kb.demonstration
# .parse_label); this file says what the words mean.  Keys:
#   dataset:     name of the dataset this map is for.
#   fps:         frames per second of the dataset's videos (segment times are converted to seconds).
#   background:  labels that are not manipulation segments (dropped on reading).
#   relations:   preposition -> first-order relation its target gets (place_tomato_into_bowl ->
#                in(tomato, bowl)).
#   states:      verb -> state word the object has afterwards (cut_tomato -> state(tomato, cut));
#                a verb not listed gives done(verb, object).
#   classes:     verb -> manipulation class (seed 001, Fig. 1): transport, device or tool; default
#                transport.
#   overrides:   label -> {action, object, target, relation} for labels the generic parse gets wrong.
dataset: default
fps: 30
background: [SIL, action_start, action_end, SOS, EOS]
relations:
  into: in
  in: in
  to: in
  onto: "on"
  "on": "on"
  at: at
  from: from
  with: with
states:
  cut: cut
  peel: peeled
  mix: mixed
  stir: stirred
  fry: fried
  crack: cracked
  squeeze: squeezed
  smear: smeared
  butter: buttered
  stirfry: fried
classes:
  place: transport
  put: transport
  take: transport
  serve: transport
  cut: tool
  peel: tool
  mix: tool
  stir: tool
  stirfry: tool
  fry: tool
  pour: tool
  add: tool
  spoon: tool
  smear: tool
  butter: tool
  crack: tool
  squeeze: device
overrides: {}
