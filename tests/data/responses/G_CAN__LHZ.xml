<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>IRIS-DMC</Source>
  <Sender>IRIS-DMC</Sender>
  <Module>IRIS WEB SERVICE: fdsnws-station | version: 1.1.52</Module>
  <ModuleURI>https://service.iris.edu/fdsnws/station/1/query?net=G&amp;sta=CAN&amp;cha=LHZ&amp;starttime=2004-12-26&amp;endtime=2004-12-26&amp;level=response&amp;format=xml&amp;includecomments=true&amp;nodata=404</ModuleURI>
  <Created>2023-07-25T14:33:04.207100Z</Created>
  <Network code="G" startDate="1982-01-01T00:00:00.000000Z" restrictedStatus="open" alternateCode="GEOSCOPE">
    <Description>GEOSCOPE ()</Description>
    <Identifier type="DOI">10.18715/GEOSCOPE.G
   </Identifier>
    <TotalNumberStations>55</TotalNumberStations>
    <SelectedNumberStations>1</SelectedNumberStations>
    <Station code="CAN" startDate="1987-11-27T00:00:00.000000Z" restrictedStatus="open">
      <Latitude unit="DEGREES">-35.318715</Latitude>
      <Longitude unit="DEGREES">148.996325</Longitude>
      <Elevation>700.0</Elevation>
      <Site>
        <Name>Canberra, Australia</Name>
      </Site>
      <CreationDate>1987-11-27T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>35</TotalNumberChannels>
      <SelectedNumberChannels>1</SelectedNumberChannels>
      <Channel code="LHZ" startDate="1989-06-02T00:00:00.000000Z" endDate="2006-12-10T02:00:00.000000Z" restrictedStatus="open" locationCode="">
        <Latitude unit="DEGREES">-35.318715</Latitude>
        <Longitude unit="DEGREES">148.996325</Longitude>
        <Elevation>700.0</Elevation>
        <Depth>0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">1.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.015</ClockDrift>
        <Sensor>
          <Description>STRECKEISEN STS1</Description>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>1844840000.0</Value>
            <Frequency>0.01</Frequency>
            <InputUnits>
              <Name>m/s</Name>
              <Description>VELOCITY in Meters Per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>counts</Name>
              <Description>DIGITAL UNIT in Counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>m/s</Name>
                <Description>VELOCITY in Meters Per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (HERTZ)</PzTransferFunctionType>
              <NormalizationFactor>100.295</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.01</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-0.00196389</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.00196448</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-0.00196389</Real>
                <Imaginary minusError="0.0" plusError="0.0">-0.00196448</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-6.235</Real>
                <Imaginary minusError="0.0" plusError="0.0">7.81823</Imaginary>
              </Pole>
              <Pole number="3">
                <Real minusError="0.0" plusError="0.0">-6.235</Real>
                <Imaginary minusError="0.0" plusError="0.0">-7.81823</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>2252.0</Value>
              <Frequency>0.01</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <PolesZeros>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (HERTZ)</PzTransferFunctionType>
              <NormalizationFactor>15301.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.01</NormalizationFrequency>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-4.83034</Real>
                <Imaginary minusError="0.0" plusError="0.0">1.25225</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-4.83034</Real>
                <Imaginary minusError="0.0" plusError="0.0">-1.25225</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-3.5344</Real>
                <Imaginary minusError="0.0" plusError="0.0">3.5155</Imaginary>
              </Pole>
              <Pole number="3">
                <Real minusError="0.0" plusError="0.0">-3.5344</Real>
                <Imaginary minusError="0.0" plusError="0.0">-3.5155</Imaginary>
              </Pole>
              <Pole number="4">
                <Real minusError="0.0" plusError="0.0">-1.29488</Real>
                <Imaginary minusError="0.0" plusError="0.0">4.8011</Imaginary>
              </Pole>
              <Pole number="5">
                <Real minusError="0.0" plusError="0.0">-1.29488</Real>
                <Imaginary minusError="0.0" plusError="0.0">-4.8011</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.01</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>counts</Name>
                <Description>DIGITAL UNIT in Counts</Description>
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
              <Value>819200.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <Coefficients>
              <InputUnits>
                <Name>counts</Name>
                <Description>DIGITAL UNIT in Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>counts</Name>
                <Description>DIGITAL UNIT in Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator minusError="0.0" plusError="0.0">-1.37791e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-6.50207e-09</Numerator>
              <Numerator minusError="0.0" plusError="0.0">4.12298e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.61024e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">3.48144e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">5.23953e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">5.1633e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.68504e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-9.01955e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-2.40573e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-3.92826e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-4.53591e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-3.07119e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.31791e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">8.45268e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.6501e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">2.18798e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">2.00598e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">7.3645e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.6633e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-4.7042e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-7.31531e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-8.0559e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-5.61434e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">5.11834e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.39757e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00018454</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.000238511</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.000216845</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.65919e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000112583</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000359675</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000558182</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000609312</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000438741</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-3.59549e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.000519576</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00106069</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00137144</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00125805</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.000632719</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000419908</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00162522</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00257098</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00282804</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00211048</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000423021</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00186453</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0040629</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0053411</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00500105</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0027684</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00100509</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00532275</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00875579</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00986079</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00769521</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00226706</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00525413</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0126879</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0173759</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0169908</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0104044</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00165914</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0164315</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0295065</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0358112</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0309306</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0124392</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0191435</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0600871</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.104009</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.143173</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.170214</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.179864</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.170214</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.143173</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.104009</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0600871</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0191435</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0124392</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0309306</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0358112</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0295065</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0164315</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00165914</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0104044</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0169908</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0173759</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0126879</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00525413</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00226706</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00769521</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00986079</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00875579</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00532275</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00100509</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0027684</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00500105</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0053411</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0040629</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00186453</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000423021</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00211048</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00282804</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00257098</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00162522</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000419908</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.000632719</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00125805</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00137144</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00106069</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.000519576</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-3.59549e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000438741</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000609312</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000558182</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000359675</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.000112583</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.65919e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.000216845</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.000238511</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00018454</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.39757e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">5.11834e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-5.61434e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-8.0559e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-7.31531e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-4.7042e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.6633e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">7.3645e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">2.00598e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">2.18798e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.6501e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">8.45268e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.31791e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-3.07119e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-4.53591e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-3.92826e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-2.40573e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-9.01955e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.68504e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">5.1633e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">5.23953e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">3.48144e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.61024e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">4.12298e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-6.50207e-09</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.37791e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">20.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="5">
            <Coefficients>
              <InputUnits>
                <Name>counts</Name>
                <Description>DIGITAL UNIT in Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>counts</Name>
                <Description>DIGITAL UNIT in Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator minusError="0.0" plusError="0.0">2.8063e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">7.6076e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.4e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.6583e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">3.0363e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-4.8137e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.6737e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-3.893e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-7.4176e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.2279e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.803e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-2.3505e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-2.6659e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-2.4577e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.3777e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.1279e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">4.6381e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.7759e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00015918</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00022162</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00027077</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00028783</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00025192</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00014396</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-4.8012e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00032294</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00066145</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0010224</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0013429</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0015435</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0015377</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0012476</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00062234</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00034285</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00159</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0029896</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0043419</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.005393</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0058643</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0054955</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0040952</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0015934</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0019143</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0061389</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.010594</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.014625</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.017461</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.018308</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.016443</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.01133</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0027142</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0093044</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.024236</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.041215</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.059066</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.076411</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.091812</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.10393</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.11167</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.11434</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.11167</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.10393</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.091812</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.076411</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.059066</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.041215</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.024236</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0093044</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0027142</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.01133</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.016443</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.018308</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.017461</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.014625</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.010594</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0061389</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0019143</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0015934</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0040952</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0054955</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0058643</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.005393</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0043419</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.0029896</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00159</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00034285</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00062234</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0012476</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0015377</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0015435</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0013429</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.0010224</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00066145</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-0.00032294</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-4.8012e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00014396</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00025192</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00028783</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00027077</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00022162</Numerator>
              <Numerator minusError="0.0" plusError="0.0">0.00015918</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.7759e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">4.6381e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">9.1279e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.3777e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-2.4577e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-2.6659e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-2.3505e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.803e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.2279e-05</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-7.4176e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-3.893e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-1.6737e-06</Numerator>
              <Numerator minusError="0.0" plusError="0.0">-4.8137e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">3.0363e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.6583e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">1.4e-07</Numerator>
              <Numerator minusError="0.0" plusError="0.0">7.6076e-08</Numerator>
              <Numerator minusError="0.0" plusError="0.0">2.8063e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">5.0</InputSampleRate>
              <Factor>5</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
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
