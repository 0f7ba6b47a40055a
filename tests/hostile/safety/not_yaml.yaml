version: 1
walls: [ {
