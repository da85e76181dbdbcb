name: twice
groups: [[FL, HR], [FR, HL, FL]]
limiter: while-returning
