scene: 1
render: {width: 100000, height: 36}
