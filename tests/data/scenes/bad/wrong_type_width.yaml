scene: 1
render: {width: wide}
