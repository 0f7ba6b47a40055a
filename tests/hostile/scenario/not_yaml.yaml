version: 1
expect: [ {
