scene: 1
render: {shutter: 0.5}
