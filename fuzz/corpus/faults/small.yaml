activities: {P2: searching, P9: exploring}
faults:
  - {name: stop, kind: stop, from: all, place: {name: stopped}, enter: "stop {id} {name}"}
  - {name: link, kind: hold, from: [P2], place: "held {activity}", enter: lost, leave: back, offset: [40, 0]}
