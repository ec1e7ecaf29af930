name: base
