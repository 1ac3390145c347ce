# Genetic algorithm (issue 5)
