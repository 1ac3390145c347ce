; Two cities with an airport and a post office each; one package goes across, one within.
(define (problem two-cities)
  (:domain logistics)
  (:objects city1 city2 - city
            apt1 apt2 - airport
            po1 po2 - location
            truck1 truck2 - truck
            plane1 - airplane
            pkg1 pkg2 - package)
  (:init (in-city apt1 city1) (in-city po1 city1) (in-city apt2 city2) (in-city po2 city2)
         (at truck1 po1) (at truck2 apt2) (at plane1 apt1)
         (at pkg1 po1) (at pkg2 apt2))
  (:goal (and (at pkg1 po2) (at pkg2 po2))))
