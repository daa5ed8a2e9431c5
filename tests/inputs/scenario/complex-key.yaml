? {a: 1}
: calibrate-skin
name: x
