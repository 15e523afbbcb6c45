<?xml version="1.0"?>
<!DOCTYPE dispatchDataResponse [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;&a;">]>
<dispatchDataResponse xmlns="http://www.broservices.nl/xsd/dsbhr-gt/2.1"><dispatchDocument><BHR_GT_O>&b;</BHR_GT_O></dispatchDocument></dispatchDataResponse>
