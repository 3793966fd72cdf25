{name: it, map: {size: 60}, planner: {reference_iterations: 1e20}, robots: [{id: a, start: [10,10,0], goal: [50,10,0]}]}
