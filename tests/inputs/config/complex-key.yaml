? [robot, buses]
: x
