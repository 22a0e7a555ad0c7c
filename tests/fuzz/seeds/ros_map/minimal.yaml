image: "map.png"
resolution: 5.0e-2
origin: [0.0, 0.0, 0.0]
