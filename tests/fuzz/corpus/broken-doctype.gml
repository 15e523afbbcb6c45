<?xml version="1.0"?>
<!DOCTYPE x [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;&a;">]>
<sbrt:StackCoverage xmlns:sbrt="http://strata.example.org/sbrt/1.0">&b;</sbrt:StackCoverage>
