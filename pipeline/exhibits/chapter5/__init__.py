"""Chapter 5's exhibits from the HRC measures and interviews; the car task's Tables 6.2,
6.4 and 6.8-6.9 reuse its builders."""
