# Bad: not YAML (an unclosed flow sequence).
name: [unclosed
world: {bounds: 
