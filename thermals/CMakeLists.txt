# thermals: the atmosphere and what a glider can learn about it.
