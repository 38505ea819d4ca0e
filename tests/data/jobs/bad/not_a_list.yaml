# jobs must be a list
batch: 1
jobs:
  name: a
