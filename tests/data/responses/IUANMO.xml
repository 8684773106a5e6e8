<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>IRIS-DMC</Source>
  <Sender>IRIS-DMC</Sender>
  <Module>IRIS WEB SERVICE: fdsnws-station | version: 1.1.16</Module>
  <ModuleURI>https://service.iris.edu/fdsnws/station/1/query?network=IU&amp;level=response&amp;station=ANMO&amp;location=00&amp;starttime=2010-01-01T12%3A00%3A00.000000&amp;endtime=2010-01-01T12%3A00%3A01.000000&amp;channel=LHZ</ModuleURI>
  <Created>2015-08-31T14:11:19.000000Z</Created>
  <Network code="IU" startDate="1988-01-01T00:00:00.000000Z" endDate="2500-12-31T23:59:59.000000Z" restrictedStatus="open">
    <Description>Global Seismograph Network (GSN - IRIS/USGS)</Description>
    <TotalNumberStations>268</TotalNumberStations>
    <SelectedNumberStations>1</SelectedNumberStations>
    <Station code="ANMO" startDate="2008-06-30T20:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open">
      <Latitude unit="DEGREES">34.94591</Latitude>
      <Longitude unit="DEGREES">-106.4572</Longitude>
      <Elevation>1820.0</Elevation>
      <Site>
        <Name>Albuquerque, New Mexico, USA</Name>
      </Site>
      <CreationDate>1989-08-29T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>150</TotalNumberChannels>
      <SelectedNumberChannels>1</SelectedNumberChannels>
      <Channel code="LHZ" startDate="2008-06-30T20:00:00.000000Z" endDate="2011-02-18T19:11:00.000000Z" restrictedStatus="open" locationCode="00">
        <Latitude unit="DEGREES">34.945981</Latitude>
        <Longitude unit="DEGREES">-106.457133</Longitude>
        <Elevation>1671.0</Elevation>
        <Depth>145.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">1.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Description>Geotech KS-54000 Borehole Seismometer</Description>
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
              <NormalizationFactor>86282.9</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-59.4313</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-22.7121</Real>
                <Imaginary minusError="0.0" plusError="0.0">27.1065</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-22.7121</Real>
                <Imaginary minusError="0.0" plusError="0.0">-27.1065</Imaginary>
              </Pole>
              <Pole number="3">
                <Real minusError="0.0" plusError="0.0">-0.0048004</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="4">
                <Real minusError="0.000239628" plusError="0.000239628">-0.0738854</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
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
              <InputSampleRate unit="HERTZ">1.0</InputSampleRate>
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
              <Numerator minusError="0.00000" plusError="0.00000">1.21993e-16</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">3.16192e-10</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-4.31465e-08</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-5.63556e-07</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.000126701</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.00365814</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.000167531</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.00540451</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.0127861</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.0180357</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.0147312</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.00322694</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.0385969</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.0888353</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.148243</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.217766</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.809914</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.124596</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.123041</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.0889975</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.0485016</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.0142591</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.00689639</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.0144434</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.0124286</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-0.00656873</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.00152204</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">0.00314209</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">3.65627e-05</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-2.15299e-06</Numerator>
              <Numerator minusError="0.00000" plusError="0.00000">-2.59783e-07</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">1.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>15.93</Delay>
              <Correction>15.93</Correction>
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
