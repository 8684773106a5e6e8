<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>IRIS-DMC</Source>
  <Sender>IRIS-DMC</Sender>
  <Module>IRIS WEB SERVICE: fdsnws-station | version: 1.1.4</Module>
  <ModuleURI>https://service.iris.edu/fdsnws/station/1/query?starttime=2013-01-01&amp;network=IU&amp;sta=ANMO&amp;channel=BHZ&amp;location=00&amp;level=response&amp;nodata=404</ModuleURI>
  <Created>2014-09-12T12:04:20.000000Z</Created>
  <Network code="IU" startDate="1988-01-01T00:00:00.000000Z" endDate="2500-12-12T23:59:59.000000Z" restrictedStatus="open">
    <Description>Global Seismograph Network (GSN - IRIS/USGS)</Description>
    <TotalNumberStations>262</TotalNumberStations>
    <SelectedNumberStations>1</SelectedNumberStations>
    <Station code="ANMO" startDate="2008-06-30T20:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open">
      <Latitude unit="DEGREES">34.94591</Latitude>
      <Longitude unit="DEGREES">-106.4572</Longitude>
      <Elevation>1820.0</Elevation>
      <Site>
        <Name>Albuquerque, New Mexico, USA</Name>
      </Site>
      <CreationDate>1989-08-29T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>141</TotalNumberChannels>
      <SelectedNumberChannels>1</SelectedNumberChannels>
      <Channel code="BHZ" startDate="2012-03-12T20:28:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="00">
        <Latitude unit="DEGREES">34.945981</Latitude>
        <Longitude unit="DEGREES">-106.457133</Longitude>
        <Elevation>1671.0</Elevation>
        <Depth>145.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">20.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>Geotech KS-54000 Borehole Seismometer</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>3275080000.0</Value>
            <Frequency>0.02</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters Per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>Digital Counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters Per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>83826.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-53.3317</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-24.9001</Real>
                <Imaginary>27.1065</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-24.9001</Real>
                <Imaginary>-27.1065</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-0.0048004</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-0.0737098</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1952.1</Value>
              <Frequency>0.02</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">20.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1677720.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>-3.65342e-17</Numerator>
              <Numerator>3.67488e-08</Numerator>
              <Numerator>-4.2706e-07</Numerator>
              <Numerator>1.14502e-06</Numerator>
              <Numerator>-1.87594e-07</Numerator>
              <Numerator>-3.37274e-07</Numerator>
              <Numerator>2.78747e-06</Numerator>
              <Numerator>-3.74403e-06</Numerator>
              <Numerator>5.41172e-06</Numerator>
              <Numerator>7.47336e-06</Numerator>
              <Numerator>-0.000517759</Numerator>
              <Numerator>0.000210677</Numerator>
              <Numerator>4.63258e-05</Numerator>
              <Numerator>-0.000608222</Numerator>
              <Numerator>0.00144175</Numerator>
              <Numerator>-0.00240627</Numerator>
              <Numerator>0.00322534</Numerator>
              <Numerator>-0.00350639</Numerator>
              <Numerator>0.00281441</Numerator>
              <Numerator>-0.000771971</Numerator>
              <Numerator>-0.00280512</Numerator>
              <Numerator>0.00777805</Numerator>
              <Numerator>-0.0135815</Numerator>
              <Numerator>0.0191765</Numerator>
              <Numerator>-0.0229704</Numerator>
              <Numerator>0.0240398</Numerator>
              <Numerator>-0.0220986</Numerator>
              <Numerator>0.00860734</Numerator>
              <Numerator>0.0117525</Numerator>
              <Numerator>-0.0447787</Numerator>
              <Numerator>0.0964923</Numerator>
              <Numerator>-0.191755</Numerator>
              <Numerator>0.527652</Numerator>
              <Numerator>0.724167</Numerator>
              <Numerator>-0.156905</Numerator>
              <Numerator>0.0442574</Numerator>
              <Numerator>0.00314168</Numerator>
              <Numerator>-0.0266714</Numerator>
              <Numerator>0.0361532</Numerator>
              <Numerator>-0.0385687</Numerator>
              <Numerator>0.0310842</Numerator>
              <Numerator>-0.0235259</Numerator>
              <Numerator>0.0153211</Numerator>
              <Numerator>-0.00740398</Numerator>
              <Numerator>0.00109645</Numerator>
              <Numerator>0.00309797</Numerator>
              <Numerator>-0.0051932</Numerator>
              <Numerator>0.00556131</Numerator>
              <Numerator>-0.0047611</Numerator>
              <Numerator>0.00338213</Numerator>
              <Numerator>-0.00192052</Numerator>
              <Numerator>0.000715218</Numerator>
              <Numerator>7.67719e-05</Numerator>
              <Numerator>-0.000451897</Numerator>
              <Numerator>0.0005027</Numerator>
              <Numerator>-0.000565037</Numerator>
              <Numerator>-5.568e-05</Numerator>
              <Numerator>1.57736e-05</Numerator>
              <Numerator>-1.41985e-06</Numerator>
              <Numerator>8.14909e-07</Numerator>
              <Numerator>6.80795e-07</Numerator>
              <Numerator>-1.25273e-06</Numerator>
              <Numerator>1.52435e-06</Numerator>
              <Numerator>-2.83336e-07</Numerator>
              <Numerator>-1.06384e-08</Numerator>
              <Numerator>1.25712e-09</Numerator>
              <Numerator>-5.42954e-11</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">20.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>1.6305</Delay>
              <Correction>1.6305</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
