robot: planar2
links: [upper, lower]
