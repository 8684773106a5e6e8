<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>ObsPy's obspy.io.xseed version 1.3.0</Source>
  <Module>ObsPy 1.3.0</Module>
  <ModuleURI>https://www.obspy.org</ModuleURI>
  <Created>2023-03-15T16:41:27.495259Z</Created>
  <Network code="NO">
    <Station code="XXX" startDate="2000-01-01T00:00:00.000000Z">
      <Latitude unit="DEGREES">0.0</Latitude>
      <Longitude unit="DEGREES">0.0</Longitude>
      <Elevation unit="METERS">0.0</Elevation>
      <Site>
        <Name></Name>
      </Site>
      <CreationDate>2023-03-07T09:21:37.786000Z</CreationDate>
      <Channel code="SHZ" startDate="2000-01-01T00:00:00.000000Z" endDate="2009-01-01T00:00:00.000000Z" locationCode="">
        <Latitude unit="DEGREES">0.0</Latitude>
        <Longitude unit="DEGREES">0.0</Longitude>
        <Elevation unit="METERS">0.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <SampleRate unit="SAMPLES/S">20.0</SampleRate>
        <Sensor>
          <Type></Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>17009200000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>V</Name>
              <Description>Volts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <ResponseList>
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <ResponseListElement>
                <Frequency unit="HERTZ">0.1172</Frequency>
                <Amplitude>0.00138495</Amplitude>
                <Phase unit="DEGREES">-5.0</Phase>
              </ResponseListElement>
              <ResponseListElement>
                <Frequency unit="HERTZ">0.1367</Frequency>
                <Amplitude>0.00247239</Amplitude>
                <Phase unit="DEGREES">-7.5</Phase>
              </ResponseListElement>
              <ResponseListElement>
                <Frequency unit="HERTZ">0.1563</Frequency>
                <Amplitude>0.00422287</Amplitude>
                <Phase unit="DEGREES">-8.78</Phase>
              </ResponseListElement>
              <ResponseListElement>
                <Frequency unit="HERTZ">3.3594</Frequency>
                <Amplitude>68.5493</Amplitude>
                <Phase unit="DEGREES">-167.3</Phase>
              </ResponseListElement>
              <ResponseListElement>
                <Frequency unit="HERTZ">3.3789</Frequency>
                <Amplitude>69.3155</Amplitude>
                <Phase unit="DEGREES">-167.44</Phase>
              </ResponseListElement>
              <ResponseListElement>
                <Frequency unit="HERTZ">3.3984</Frequency>
                <Amplitude>70.134</Amplitude>
                <Phase unit="DEGREES">-167.56</Phase>
              </ResponseListElement>
            </ResponseList>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
